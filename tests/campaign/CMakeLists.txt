# vescampaign (campaign/): unit tests of the file format, the plan and the summary quantities,
# and whole campaigns through sim_node here and through a local Slurm cluster.
# ctest names start with campaign_ (those through Slurm contain slurm).
file(GLOB campaign_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${campaign_test_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE ves_campaign GTest::gtest GTest::gtest_main)
  ves_target_warnings(${stem})
  gtest_discover_tests(${stem} TEST_PREFIX campaign_ DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS campaign)
endforeach()
