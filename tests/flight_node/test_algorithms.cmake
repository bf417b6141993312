# Test algorithms for tests/flight_node/algorithm_registry_test.cpp (shared libraries loaded with
# dlopen): state_hook_algorithm.c with the complete state hook (and this API version), with
# flight_state_restore() left out, built against another API version, and without flight_step().
# Included after ves_add_tests(.../flight_node) by tests/CMakeLists.txt and, in a
# VES_FLIGHT_ONLY tree, by tests/flight_only/CMakeLists.txt.
foreach(variant complete partial wrong_version no_step)
  add_library(ves_test_state_hook_${variant} MODULE
              ${CMAKE_CURRENT_LIST_DIR}/state_hook_algorithm.c)
  target_include_directories(ves_test_state_hook_${variant} PRIVATE
                             ${PROJECT_SOURCE_DIR}/flight_node/include)
  target_compile_options(ves_test_state_hook_${variant} PRIVATE -std=c99 -Wall -Wextra -pedantic
                         -Werror)
endforeach()
target_compile_definitions(ves_test_state_hook_complete PRIVATE
                           VES_TEST_API_VERSION=VES_FLIGHT_API_VERSION)
target_compile_definitions(ves_test_state_hook_partial PRIVATE VES_TEST_WITHOUT_RESTORE)
target_compile_definitions(ves_test_state_hook_wrong_version PRIVATE
                           "VES_TEST_API_VERSION=(VES_FLIGHT_API_VERSION + 1)")
target_compile_definitions(ves_test_state_hook_no_step PRIVATE VES_TEST_WITHOUT_STEP)
add_dependencies(algorithm_registry_test ves_test_state_hook_complete ves_test_state_hook_partial
                 ves_test_state_hook_wrong_version ves_test_state_hook_no_step)
target_compile_definitions(algorithm_registry_test PRIVATE
  VES_TEST_STATE_HOOK_COMPLETE="$<TARGET_FILE:ves_test_state_hook_complete>"
  VES_TEST_STATE_HOOK_PARTIAL="$<TARGET_FILE:ves_test_state_hook_partial>"
  VES_TEST_WRONG_API_VERSION="$<TARGET_FILE:ves_test_state_hook_wrong_version>"
  VES_TEST_WITHOUT_STEP="$<TARGET_FILE:ves_test_state_hook_no_step>")
