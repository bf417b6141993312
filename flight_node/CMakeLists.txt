# flight_node: the Table 2 C API (include/vesflight.h), its runner, the example algorithms and
# the flight_node program. Builds on its own: C99 + Fast DDS, no physics.

# The C API and the runner (no DDS): also linked into sim_node for in-process (free) runs.
add_library(ves_flight_api STATIC src/flight_api.cpp src/flight_runner.cpp
                                  src/flight_state_envelope.cpp src/algorithm_registry.cpp
                                  src/algorithm_parameters.cpp)
set_target_properties(ves_flight_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ves_flight_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ves_flight_api PUBLIC ves_messages ${CMAKE_DL_LIBS})
ves_target_warnings(ves_flight_api)

# Example algorithms: plain C99, -Wall -Wextra -pedantic -Werror. Each is built twice:
#   libves_algo_<name>.so   for `flight_node --algorithm path/libves_algo_<name>.so`
#   built in                with its entry points renamed to ves_builtin_<name>_init/_step
#                           (and its state hook to ves_builtin_<name>_state_size/_save/_restore)
# -ffp-contract=off as for C++: built-in, plugin and sim_node copies give bitwise equal results.
set(VES_FLIGHT_C_FLAGS -std=c99 -Wall -Wextra -pedantic -Werror -ffp-contract=off)
set(VES_BUILTIN_ALGORITHMS constant_voltage spin_control reference)
set(builtin_objects)
foreach(algo ${VES_BUILTIN_ALGORITHMS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/algorithms/${algo}.c)
  add_library(ves_algo_${algo} MODULE ${src})
  target_include_directories(ves_algo_${algo} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(ves_algo_${algo} PRIVATE ${VES_FLIGHT_C_FLAGS})
  target_link_libraries(ves_algo_${algo} PRIVATE m)
  add_library(ves_algo_${algo}_builtin OBJECT ${src})
  set_target_properties(ves_algo_${algo}_builtin PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(ves_algo_${algo}_builtin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(ves_algo_${algo}_builtin PRIVATE ${VES_FLIGHT_C_FLAGS})
  target_compile_definitions(ves_algo_${algo}_builtin PRIVATE
    flight_init=ves_builtin_${algo}_init flight_step=ves_builtin_${algo}_step
    flight_state_size=ves_builtin_${algo}_state_size
    flight_state_save=ves_builtin_${algo}_state_save
    flight_state_restore=ves_builtin_${algo}_state_restore)
  list(APPEND builtin_objects $<TARGET_OBJECTS:ves_algo_${algo}_builtin>)
endforeach()
target_sources(ves_flight_api PRIVATE ${builtin_objects})
target_link_libraries(ves_flight_api PUBLIC m)

# The program's command line (a library of its own so tests/flight_node can parse with it).
add_library(ves_flight_node_options STATIC src/flight_node_options.cpp)
target_include_directories(ves_flight_node_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ves_flight_node_options PUBLIC ves_dds ves_flight_api)
ves_target_warnings(ves_flight_node_options)

# The program. ENABLE_EXPORTS: a dlopen'ed algorithm resolves the C API from the executable.
add_executable(flight_node src/flight_node_main.cpp)
target_link_libraries(flight_node PRIVATE ves_flight_api ves_flight_node_options ves_dds)
set_target_properties(flight_node PROPERTIES ENABLE_EXPORTS ON)
ves_target_warnings(flight_node)

# --- the flight SDK: `cmake --install` (docs/flight_api.md, "Build your own algorithm") -------
# vesflight.h, flight_node, a CMake package (find_package(vesflight)), a pkg-config file and the
# template algorithm to copy. An out-of-tree algorithm links no library: the programs export the
# C API (ENABLE_EXPORTS) that a dlopen'ed algorithm resolves.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/vesflight.h ves_api_version_line
     REGEX "^#define VES_FLIGHT_API_VERSION [0-9]+")
string(REGEX REPLACE ".* ([0-9]+).*" "\\1" VES_FLIGHT_API_VERSION "${ves_api_version_line}")
install(FILES include/vesflight.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS flight_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(ves_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vesflight)
configure_package_config_file(sdk/vesflightConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vesflightConfig.cmake INSTALL_DESTINATION ${ves_cmake_dir}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vesflightConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vesflightConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vesflightConfigVersion.cmake
        DESTINATION ${ves_cmake_dir})
# The pkg-config file finds the prefix relative to itself (${pcfiledir}), so it is relocatable.
file(RELATIVE_PATH VES_PC_PREFIX_FROM_PCFILEDIR /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(sdk/vesflight.pc.in ${CMAKE_CURRENT_BINARY_DIR}/vesflight.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vesflight.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples/template_algorithm
        DESTINATION ${CMAKE_INSTALL_DATADIR}/vesflight)
