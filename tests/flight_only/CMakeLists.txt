# Building flight_node alone (VES_FLIGHT_ONLY, docs/flight_api.md "Building flight_node alone").
#
#   in a VES_FLIGHT_ONLY=ON tree: the flight API and DDS conversion unit tests (tests/flight_node,
#                                 tests/idl), nothing else
#   in the full tree:             flight_only_build, which configures a fresh VES_FLIGHT_ONLY=ON
#                                 tree of this source, builds flight_node there and checks that
#                                 no physics/Lua/netCDF/GL dependency was looked for

if(VES_FLIGHT_ONLY)
  include(GoogleTest)
  ves_add_tests(${PROJECT_SOURCE_DIR}/tests/flight_node LABEL flight LIBS ves_flight_api ves_flight_node_options)
  include(${PROJECT_SOURCE_DIR}/tests/flight_node/test_algorithms.cmake)
  ves_add_tests(${PROJECT_SOURCE_DIR}/tests/idl LABEL flight LIBS ves_dds)
  return()
endif()

# The same generator and compilers as this tree; -j2: the machine's cores are shared.
add_test(NAME flight_only_build
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DC_COMPILER=${CMAKE_C_COMPILER}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DJOBS=2
                 -DFULL_CACHE=${CMAKE_BINARY_DIR}/CMakeCache.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/flight_only_build.cmake)
# About 1-2 min on 2 shared cores (fastddsgen + ves_idl + ves_dds + flight_node); 600 s margin.
set_tests_properties(flight_only_build PROPERTIES LABELS flight_only TIMEOUT 600)
