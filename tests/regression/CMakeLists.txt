# End to end through the CLI on the shipped tasks.
# Every command of README.md and docs/TUTORIAL.md, in order, in a fresh folder (a
# sanitizer build leaves out the synths over a Timor module set, too slow instrumented).
if(MODSYNTH_SANITIZE)
  set(docs_commands_flags --skip-slow)
endif()
add_test(NAME docs_commands
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands.py $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}
                 ${docs_commands_flags})
set_tests_properties(docs_commands PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME cli_check
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
add_test(NAME synth_regression
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/synth_regression.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(synth_regression PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME busy_determinism
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/busy_determinism.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
# Label `speed`: these need the uninstrumented build's speed to stay inside wall-clock
# caps (the sanitizer run of .ci/run leaves them out).
set_tests_properties(busy_determinism PROPERTIES LABELS "regression;speed" TIMEOUT 300 RUN_SERIAL TRUE)
# The robustness issue's reproducers; a sanitizer build checks statuses, not seconds.
if(MODSYNTH_SANITIZE)
  set(robustness_flags --no-timing)
endif()
add_test(NAME robustness
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks
                 ${robustness_flags})
set_tests_properties(robustness PROPERTIES LABELS regression TIMEOUT 600 RUN_SERIAL TRUE)
# The second round: output paths, confined names and reads, bounded resources, folder
# safety by content, batch children and locks, escaping, flag values (a sanitizer build
# again checks statuses, not seconds).
add_test(NAME robustness_paths
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness_paths.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks
                 ${robustness_flags})
set_tests_properties(robustness_paths PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME infeasible_tasks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/infeasible_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(infeasible_tasks PROPERTIES LABELS "regression;speed" TIMEOUT 600)
add_test(NAME batch_local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_local.sh $<TARGET_FILE:modsynth>)
set_tests_properties(batch_local PROPERTIES LABELS "regression;speed" TIMEOUT 300)
# A real single-node Slurm on loopback (tests/slurm/): it installs slurm-wlm and munge
# if they are missing and needs root; otherwise it reports itself skipped.
add_test(NAME batch_on_slurm
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/batch_on_slurm.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR})
set_tests_properties(batch_on_slurm PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_test(NAME paper_tasks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks/paper)
set_tests_properties(paper_tasks PROPERTIES LABELS "regression;paper" TIMEOUT 600)
add_test(NAME refine_tasks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refine_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(refine_tasks PROPERTIES LABELS "regression;speed" TIMEOUT 300)
# The comparison script on two tasks (one per method), so it cannot rot; the full run
# is a benchmark (bench/RESULTS.md), not a test.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME bench_smoke
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/paper_tables.py --smoke
                   --build ${PROJECT_BINARY_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke)
  set_tests_properties(bench_smoke PROPERTIES LABELS "regression;bench" TIMEOUT 300
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
add_test(NAME elimination_tasks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/elimination_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(elimination_tasks PROPERTIES LABELS regression TIMEOUT 600)
add_test(NAME joint_limits
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/joint_limits.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(joint_limits PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME load_limits
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/load_limits.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(load_limits PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME keep_designs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/keep_designs.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(keep_designs PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME alphabet_tasks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/alphabet_tasks.sh $<TARGET_FILE:modsynth>)
set_tests_properties(alphabet_tasks PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME genetic_search
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/genetic_search.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
# Three searches of the whole alphabet: about 160 s alone under ASan, twice that beside
# other heavy tests.
set_tests_properties(genetic_search PROPERTIES LABELS regression TIMEOUT 900)
add_test(NAME shipped_searches
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_searches.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks
                 ${PROJECT_BINARY_DIR}/venv-pin/bin/python)
set_tests_properties(shipped_searches PROPERTIES LABELS "regression;slow;external" TIMEOUT 600)
add_test(NAME dynamics
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dynamics.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(dynamics PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME statuses COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/statuses.sh $<TARGET_FILE:modsynth>)
set_tests_properties(statuses PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mounting COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mounting.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(mounting PROPERTIES LABELS regression TIMEOUT 300)
# Issue 39: --threads and the shards of one search give one answer.
add_test(NAME parallel_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks)
set_tests_properties(parallel_shards PROPERTIES LABELS regression TIMEOUT 900)
add_test(NAME shards_on_slurm
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/shards_on_slurm.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR})
set_tests_properties(shards_on_slurm PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_test(NAME cobra_tasks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cobra_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/cobra)
set_tests_properties(cobra_tasks PROPERTIES LABELS regression TIMEOUT 600)
# The same solutions judged by Timor itself (timor-python 1.1.1, offline).
add_test(NAME external_timor
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cobra_tasks.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/cobra
                 ${PROJECT_BINARY_DIR}/venv-timor/bin/python ${PROJECT_SOURCE_DIR}/tests/external/timor/cobra_check.py)
set_tests_properties(external_timor PROPERTIES LABELS "regression;external" TIMEOUT 600)
add_test(NAME cobra_module_sets
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cobra_module_sets.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/cobra)
set_tests_properties(cobra_module_sets PROPERTIES LABELS "regression;speed" TIMEOUT 600)
add_test(NAME external_timor_module_sets
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cobra_module_sets.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/cobra
                 ${PROJECT_BINARY_DIR}/venv-timor/bin/python ${PROJECT_SOURCE_DIR}/tests/external/timor/cobra_check.py)
set_tests_properties(external_timor_module_sets PROPERTIES LABELS "regression;external;speed" TIMEOUT 600)
