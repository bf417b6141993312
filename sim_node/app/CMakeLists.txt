# sim_node: the physics server (engine selection, pacing, DDS bridge, event scripts).
add_executable(sim_node main.cpp string_simulation.cpp run_string.cpp)
target_include_directories(sim_node PRIVATE ${PROJECT_SOURCE_DIR}/sim_node/app)
target_link_libraries(sim_node PRIVATE ves_physics ves_environment ves_io ves_lua ves_dds
                      ves_flight_api OpenMP::OpenMP_CXX)
# Flight algorithms loaded with dlopen resolve the C API from this executable.
set_target_properties(sim_node PROPERTIES ENABLE_EXPORTS ON)
ves_target_warnings(sim_node)
