include(GoogleTest)

# Unit and validation tests mirror the source tree: tests/physics/bodies tests sim_node/physics/bodies.
ves_add_tests(physics/common LABEL core LIBS ves_common)
ves_add_tests(physics/integrators LABEL core LIBS ves_integrators)
ves_add_tests(physics/bodies LABEL core LIBS ves_bodies)
ves_add_tests(physics/string LABEL core LIBS ves_string)
ves_add_tests(physics/electric LABEL core LIBS ves_electric)
ves_add_tests(physics/thermal LABEL core LIBS ves_thermal)
ves_add_tests(validation LABEL core LIBS ves_physics)

# The physics core must not include DDS, Lua or GL headers.
add_test(NAME core_purity COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/sim_node/physics
         -P ${CMAKE_CURRENT_SOURCE_DIR}/physics/core_purity.cmake)
set_tests_properties(core_purity PROPERTIES LABELS core)

if(NOT VES_SANITIZE_CORE_ONLY)
  ves_add_tests(environment LABEL env LIBS ves_environment ves_physics)
  ves_add_tests(io LABEL io LIBS ves_io ves_physics)
  ves_add_tests(flight_node LABEL flight LIBS ves_flight_api ves_flight_node_options)
  include(${CMAKE_CURRENT_SOURCE_DIR}/flight_node/test_algorithms.cmake)
  ves_add_tests(idl LABEL flight LIBS ves_dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
    add_subdirectory(app)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lua/CMakeLists.txt)
    add_subdirectory(lua)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/system/CMakeLists.txt)
    add_subdirectory(system)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer_node/CMakeLists.txt)
    add_subdirectory(viewer_node)
  endif()
endif()

if(VES_BENCHMARKS AND NOT VES_SANITIZE AND NOT VES_SANITIZE_CORE_ONLY)
  add_subdirectory(bench)
endif()
