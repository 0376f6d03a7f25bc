# End to end through the CLI on the shipped tasks.
add_test(NAME cli_check
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
