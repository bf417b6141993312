# Multi-process system tests of the DDS layer: fake_sim (a SimBridge test program) drives the
# real flight_node. Every test has its own domain id and a unique partition (fake_sim's pid).
add_executable(fake_sim fake_sim.cpp)
add_dependencies(fake_sim flight_node ves_test_echo_algorithm ves_test_request_echo_algorithm
                 ves_algo_spin_control)
target_link_libraries(fake_sim PRIVATE ves_dds ves_flight_api)
target_include_directories(fake_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ves_target_warnings(fake_sim)

add_library(ves_test_echo_algorithm MODULE echo_algorithm.c)
target_include_directories(ves_test_echo_algorithm PRIVATE ${PROJECT_SOURCE_DIR}/flight_node/include)
target_compile_options(ves_test_echo_algorithm PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
target_link_libraries(ves_test_echo_algorithm PRIVATE m)

set(flight $<TARGET_FILE:flight_node> --quiet --algorithm $<TARGET_FILE:ves_test_echo_algorithm>)
# The fake_sim tests below (checked at the end).
set(ves_system_domains 181 182 183 184 185 186 187 188 189)
add_test(NAME system_lockstep_sim_first
         COMMAND fake_sim --domain 181 --ticks 300 --flight-after-ms 1000 -- ${flight})
add_test(NAME system_lockstep_flight_first
         COMMAND fake_sim --domain 182 --ticks 300 --flight-first-ms 1500 -- ${flight})
add_test(NAME system_flight_killed
         COMMAND fake_sim --domain 183 --ticks 100 --kill-flight-at 50 -- ${flight})
add_test(NAME system_sim_killed
         COMMAND fake_sim --domain 184 --kill-sim-at 50 --check none -- ${flight})
add_test(NAME system_lockstep_spin_control_shm
         COMMAND fake_sim --domain 185 --ticks 2000 --nw 12 --check inprocess:spin_control
                 --profile ves_shm --
                 $<TARGET_FILE:flight_node> --quiet --algorithm spin_control)
# The shared-library copy of spin_control (dlopen) against the built-in copy in-process; its
# state hook found by dlsym gives the built-in's state bytes.
add_test(NAME system_lockstep_spin_control_plugin
         COMMAND fake_sim --domain 186 --ticks 500 --nw 8 --check inprocess:spin_control
                 --state-at 250 --expect-hook yes --
                 $<TARGET_FILE:flight_node> --quiet --algorithm $<TARGET_FILE:ves_algo_spin_control>)
# Flight state protocol (docs/cosimulation.md): an algorithm without hook answers a state
# request with none and has_state_hook = false.
add_test(NAME system_lockstep_state_without_hook
         COMMAND fake_sim --domain 187 --ticks 50 --state-at 20 --expect-hook no -- ${flight})
# Runs "$@" and checks its exit code is 0 and its output (stdout + stderr) has the line $1.
set(ves_expect_output [=[
expect=$1; shift
out=$("$@" 2>&1); rc=$?
printf '%s
' "$out"
[ "$rc" -eq 0 ] || { echo "FAIL: exit code $rc, expected 0"; exit 1; }
printf '%s
' "$out" | grep -qF -- "$expect" || { echo "FAIL: no output line with '$expect'"; exit 1; }]=])
# A restored run: the sim stops after tick 300 and comes back as a new run whose HardwareLimits
# carry the state of tick 300; flight_node (waiting for a new sim) restores it and the commands
# stay bitwise those of the uninterrupted in-process run.
add_test(NAME system_lockstep_spin_control_restore
         COMMAND sh -c "${ves_expect_output}" sh
                 "flight_node: restored the flight state of 'spin_control' (" $<TARGET_FILE:fake_sim>
                 --domain 188 --ticks 600 --nw 8 --check inprocess:spin_control --state-at 300
                 --restart-after 300 --expect-hook yes --
                 $<TARGET_FILE:flight_node> --algorithm spin_control --on-sim-lost wait)
# A restored run whose state the algorithm cannot take (no hook): initialised anew, and said so.
add_test(NAME system_lockstep_restore_without_hook
         COMMAND sh -c "${ves_expect_output}" sh
                 "the run continues with a freshly initialised algorithm" $<TARGET_FILE:fake_sim>
                 --domain 189 --ticks 40 --check none --state-at 20 --restart-after 20
                 --expect-hook no --restore-state-of spin_control --
                 $<TARGET_FILE:flight_node> --algorithm
                 $<TARGET_FILE:ves_test_request_echo_algorithm> --on-sim-lost wait)
# A bad option is a usage error: exit code 2 (not a crash, not another error) and a message
# naming the option as typed (documented spelling or alias) and the bad value.
add_test(NAME system_flight_node_usage
         COMMAND sh -c [=[
for option in --domain_id --domain; do
  out=$("$0" $option 999 2>&1); rc=$?
  printf '%s\n' "$out"
  [ "$rc" -eq 2 ] || { echo "FAIL: $option: exit code $rc, expected 2 (usage error)"; exit 1; }
  printf '%s\n' "$out" | grep -q "option $option: '999' is not an integer in 0..232" ||
    { echo "FAIL: no usage message naming $option 999"; exit 1; }
done]=]
                 $<TARGET_FILE:flight_node>)
set_tests_properties(system_lockstep_sim_first system_lockstep_flight_first system_flight_killed
                     system_sim_killed system_lockstep_spin_control_shm
                     system_lockstep_spin_control_plugin system_lockstep_state_without_hook
                     system_lockstep_spin_control_restore system_lockstep_restore_without_hook
                     system_flight_node_usage
                     PROPERTIES LABELS system TIMEOUT 120)


# sim_node + flight_node as real processes (sim_node_system.sh; one domain id per scenario,
# 191..202).
add_executable(scene_probe scene_probe.cpp)
target_link_libraries(scene_probe PRIVATE ves_dds)
ves_target_warnings(scene_probe)
# Echoes the user requests and tether0_cut into a potentiometer setting (the cut_tether scenario
# reads back over DDS what the flight node saw).
add_library(ves_test_request_echo_algorithm MODULE request_echo_algorithm.c)
target_include_directories(ves_test_request_echo_algorithm PRIVATE
                           ${PROJECT_SOURCE_DIR}/flight_node/include)
target_compile_options(ves_test_request_echo_algorithm PRIVATE -std=c99 -Wall -Wextra -pedantic
                       -Werror)
add_dependencies(scene_probe ves_test_request_echo_algorithm)

set(ves_sim_node_scenarios determinism flight_first sim_first flight_killed_continue
                           flight_killed_stop sim_killed sim_killed_wait cut_tether scene
                           realtime udp_profile reference_modes)
set(ves_sim_node_domain 191)
foreach(scenario ${ves_sim_node_scenarios})
  add_test(NAME system_sim_node_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_node_system.sh ${scenario}
                   $<TARGET_FILE:sim_node> $<TARGET_FILE:flight_node> ${ves_sim_node_domain}
                   $<TARGET_FILE:scene_probe> $<TARGET_FILE:ves_test_request_echo_algorithm>)
  set_tests_properties(system_sim_node_${scenario} PROPERTIES LABELS system TIMEOUT 120)
  list(APPEND ves_system_domains ${ves_sim_node_domain})
  math(EXPR ves_sim_node_domain "${ves_sim_node_domain} + 1")
endforeach()

# Bodies-engine Lua models under sim_node's pacing with Scene and keys for viewers
# (lua_session_system.sh, sim_node/app/bodies_simulation.hpp, pacer.hpp); domain ids 205..208.
add_executable(lua_scene_probe lua_scene_probe.cpp)
target_link_libraries(lua_scene_probe PRIVATE ves_dds)
ves_target_warnings(lua_scene_probe)
set(ves_lua_session_domain 205)
foreach(scenario scene_keys realtime free_scene lockstep)
  add_test(NAME system_lua_session_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lua_session_system.sh ${scenario}
                   $<TARGET_FILE:sim_node> $<TARGET_FILE:lua_scene_probe>
                   ${ves_lua_session_domain})
  set_tests_properties(system_lua_session_${scenario} PROPERTIES LABELS system TIMEOUT 120)
  list(APPEND ves_system_domains ${ves_lua_session_domain})
  math(EXPR ves_lua_session_domain "${ves_lua_session_domain} + 1")
endforeach()

# Every DDS test has its own domain id (ctest -j runs them side by side): a scenario added to
# a list above must not run into the next block. (tests/viewer_node uses 211..219.)
# Checkpoint/restart of whole runs (checkpoint_system.sh); only the lockstep scenario uses DDS,
# on domain 209.
foreach(scenario string lua omni lockstep signal errors config)
  add_test(NAME system_checkpoint_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_system.sh ${scenario}
                   $<TARGET_FILE:sim_node> $<TARGET_FILE:flight_node> 209
                   ${PROJECT_SOURCE_DIR}/../shared/data/omni)
  set_tests_properties(system_checkpoint_${scenario} PROPERTIES LABELS system TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
list(APPEND ves_system_domains 209)
# tests/campaign (campaign_system.sh) uses 135-160.
foreach(d RANGE 135 160)
  list(APPEND ves_system_domains ${d})
endforeach()

# Secure mode (secure_system.sh, docs/security.md): rogues against a secured lock-step run;
# domain ids 125..131.
add_executable(rogue_publisher rogue_publisher.cpp)
target_link_libraries(rogue_publisher PRIVATE ves_dds)
add_dependencies(rogue_publisher scene_probe)
ves_target_warnings(rogue_publisher)
set(ves_secure_domain 125)
foreach(scenario rogues control_rogue control_inject gap_timeout preflight sim_node_lockstep
                 viewer_role)
  add_test(NAME system_secure_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_system.sh ${scenario}
                   $<TARGET_FILE:fake_sim> $<TARGET_FILE:flight_node>
                   $<TARGET_FILE:rogue_publisher> ${ves_secure_domain}
                   $<TARGET_FILE:sim_node> $<TARGET_FILE:viewer_node>)
  set_tests_properties(system_secure_${scenario} PROPERTIES LABELS system TIMEOUT 120)
  list(APPEND ves_system_domains ${ves_secure_domain})
  math(EXPR ves_secure_domain "${ves_secure_domain} + 1")
endforeach()

# Scripted faults through sim_node (fault_system.sh, docs/faults.md); domain ids 110..111.
set(ves_fault_domain 110)
foreach(scenario lockstep checkpoint)
  add_test(NAME system_faults_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_system.sh ${scenario}
                   $<TARGET_FILE:sim_node> $<TARGET_FILE:flight_node> ${ves_fault_domain})
  set_tests_properties(system_faults_${scenario} PROPERTIES LABELS system TIMEOUT 300)
  list(APPEND ves_system_domains ${ves_fault_domain})
  math(EXPR ves_fault_domain "${ves_fault_domain} + 1")
endforeach()

# The flight SDK (tests/flight_node/sdk_install_system.sh): cmake --install into a temporary
# prefix, algorithms built out of tree against it and flown; domain 122 (120..121: tests/interop).
add_test(NAME flight_sdk_install
         COMMAND ${PROJECT_SOURCE_DIR}/tests/flight_node/sdk_install_system.sh ${PROJECT_BINARY_DIR}
                 $<TARGET_FILE:sim_node> ${PROJECT_SOURCE_DIR} 122)
set_tests_properties(flight_sdk_install PROPERTIES LABELS system TIMEOUT 180)
list(APPEND ves_system_domains 122)

set(ves_system_domains_unique ${ves_system_domains})
list(REMOVE_DUPLICATES ves_system_domains_unique)
list(LENGTH ves_system_domains ves_n_domains)
list(LENGTH ves_system_domains_unique ves_n_unique_domains)
if(NOT ves_n_domains EQUAL ves_n_unique_domains)
  message(FATAL_ERROR "tests/system: DDS domain ids used twice: ${ves_system_domains}")
endif()

# Lua models sample the solar wind of the sim_node options: r_AU = 2 quarters the density,
# SWangle = 90 deg turns the flow to +y; realsw=true without data stops with the download hint.
add_test(NAME system_lua_solar_wind_options
         COMMAND sim_node --model ${CMAKE_CURRENT_SOURCE_DIR}/lua_solar_wind_model.lua
                 --nSW 8e6 --vSW 500e3 --r_AU 2 --SWangle 90)
set_tests_properties(system_lua_solar_wind_options PROPERTIES LABELS system
  PASS_REGULAR_EXPRESSION "solar wind n = 2e\\+06 1/m\\^3, v = \\([-0-9.e+]+, 500000, 0\\) m/s")
add_test(NAME system_lua_solar_wind_missing_data
         COMMAND sim_node --model ${CMAKE_CURRENT_SOURCE_DIR}/lua_solar_wind_model.lua
                 --realsw true --omni_dir ${CMAKE_CURRENT_BINARY_DIR}/no_omni_here)
set_tests_properties(system_lua_solar_wind_missing_data PROPERTIES LABELS system
  PASS_REGULAR_EXPRESSION "scripts/download-omni")
