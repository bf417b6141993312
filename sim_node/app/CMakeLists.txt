# sim_node: the physics server (engine selection, pacing, DDS bridge, event scripts).
# Everything but main() is in ves_sim_app so that tests/app can run simulations in-process.
file(GLOB ves_sim_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ves_sim_app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ves_sim_app STATIC ${ves_sim_app_sources})
target_include_directories(ves_sim_app PUBLIC ${PROJECT_SOURCE_DIR}/sim_node/app)
target_link_libraries(ves_sim_app PUBLIC ves_physics ves_environment ves_io ves_lua ves_dds
                      ves_flight_api OpenMP::OpenMP_CXX)
ves_target_warnings(ves_sim_app)

add_executable(sim_node main.cpp)
target_link_libraries(sim_node PRIVATE ves_sim_app)
# Flight algorithms loaded with dlopen resolve the C API from this executable.
set_target_properties(sim_node PROPERTIES ENABLE_EXPORTS ON)
ves_target_warnings(sim_node)
