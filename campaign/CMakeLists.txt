# vescampaign: campaigns of sim_node runs (docs/campaigns.md). Everything but main() is in
# ves_campaign so that tests/campaign can test the file format, the plan and the summaries.
file(GLOB ves_campaign_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ves_campaign_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ves_campaign STATIC ${ves_campaign_sources})
target_include_directories(ves_campaign PUBLIC ${PROJECT_SOURCE_DIR}/campaign)
target_link_libraries(ves_campaign PUBLIC ves_io Threads::Threads)
ves_target_warnings(ves_campaign)

add_executable(vescampaign main.cpp)
target_link_libraries(vescampaign PRIVATE ves_campaign)
# The programs of this build tree, found when they are not next to vescampaign or configured.
target_compile_definitions(vescampaign PRIVATE VES_BUILD_SIM_NODE="$<TARGET_FILE:sim_node>"
                                               VES_BUILD_FLIGHT_NODE="$<TARGET_FILE:flight_node>")
ves_target_warnings(vescampaign)
# It starts the sim_node and flight_node of this build: build them with it.
add_dependencies(vescampaign sim_node flight_node)
