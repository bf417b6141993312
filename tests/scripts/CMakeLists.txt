# Tests of scripts/ (the user's helper commands).
add_test(NAME scripts_plot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_system.sh ${PROJECT_SOURCE_DIR}/scripts/plot
                 $<TARGET_FILE:sim_node>)
set_tests_properties(scripts_plot PROPERTIES LABELS app TIMEOUT 120)
