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

# Whole campaigns (campaign_system.sh); each scenario has its own DDS domain ids (135-160 are
# the campaign tests'; tests/system checks the lists for duplicates) and partitions with the
# script's pid. slurm16 compares against local16's table (fixture campaign16).
set(campaign_work ${CMAKE_CURRENT_BINARY_DIR}/campaign_system)
set(campaign_domains_local16 135 142)
set(campaign_domains_slurm16 135 142)  # the same campaign file as local16, run after it
set(campaign_domains_resume 143 146)
set(campaign_domains_failures 147 150)
set(campaign_domains_cli 151 152)
set(campaign_domains_lockstep 153 156)
set(campaign_domains_lua 157 158)
foreach(scenario local16 slurm16 resume failures lockstep lua cli)
  add_test(NAME campaign_system_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_system.sh ${scenario}
                   $<TARGET_FILE:vescampaign> ${PROJECT_SOURCE_DIR}/scripts/slurm-local
                   ${PROJECT_SOURCE_DIR}/../shared/data/omni ${campaign_work}
                   ${campaign_domains_${scenario}})
  set_tests_properties(campaign_system_${scenario} PROPERTIES LABELS "campaign;system" TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
set_tests_properties(campaign_system_local16 PROPERTIES FIXTURES_SETUP campaign16)
set_tests_properties(campaign_system_slurm16 PROPERTIES FIXTURES_REQUIRED campaign16)
