# Test algorithms for tests/flight_node/algorithm_registry_test.cpp (shared libraries loaded with
# dlopen): state_hook_algorithm.c with the complete state hook and with flight_state_restore()
# left out. Included after ves_add_tests(.../flight_node) by tests/CMakeLists.txt and, in a
# VES_FLIGHT_ONLY tree, by tests/flight_only/CMakeLists.txt.
foreach(variant complete partial)
  add_library(ves_test_state_hook_${variant} MODULE
              ${CMAKE_CURRENT_LIST_DIR}/state_hook_algorithm.c)
  target_include_directories(ves_test_state_hook_${variant} PRIVATE
                             ${PROJECT_SOURCE_DIR}/flight_node/include)
  target_compile_options(ves_test_state_hook_${variant} PRIVATE -std=c99 -Wall -Wextra -pedantic
                         -Werror)
endforeach()
target_compile_definitions(ves_test_state_hook_partial PRIVATE VES_TEST_WITHOUT_RESTORE)
add_dependencies(algorithm_registry_test ves_test_state_hook_complete ves_test_state_hook_partial)
target_compile_definitions(algorithm_registry_test PRIVATE
  VES_TEST_STATE_HOOK_COMPLETE="$<TARGET_FILE:ves_test_state_hook_complete>"
  VES_TEST_STATE_HOOK_PARTIAL="$<TARGET_FILE:ves_test_state_hook_partial>")
