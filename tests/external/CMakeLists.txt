# Independent clients of the written files (label external): check_urdf (urdfdom's own
# tool), pinocchio (the URDF as ROS tools read it, and its inverse dynamics along the
# motions), MuJoCo (a torque-limited arm tracking the motions), HEBI's hebi-py (the HRDF) and headless
# Chromium (design_K.html). scripts/setup --tests installs them; the tests fail, naming
# that command, when one is missing.
set(results ${CMAKE_CURRENT_BINARY_DIR}/results)
set(venvs ${PROJECT_BINARY_DIR})
find_program(MODSYNTH_CHROMIUM NAMES chromium chromium-browser)
if(NOT MODSYNTH_CHROMIUM)
  set(MODSYNTH_CHROMIUM /usr/bin/chromium)
endif()
add_test(NAME external_results
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_results.sh $<TARGET_FILE:modsynth> ${PROJECT_SOURCE_DIR}/data/tasks ${results})
set_tests_properties(external_results PROPERTIES LABELS external TIMEOUT 900 FIXTURES_SETUP external_results)
set(client ${CMAKE_CURRENT_SOURCE_DIR}/run_client.sh ${results})
# Random arms of both catalogs: the chain's inverse dynamics against pinocchio's rnea.
add_executable(dynamics_samples dynamics_samples.cpp)
target_include_directories(dynamics_samples PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(dynamics_samples PRIVATE modsynth::urdf modsynth::task nlohmann_json::nlohmann_json GTest::gtest)
modsynth_executable_options(dynamics_samples)
add_test(NAME external_rnea_random
         COMMAND sh -c "$<TARGET_FILE:dynamics_samples> ${CMAKE_CURRENT_BINARY_DIR}/rnea && ${venvs}/venv-pin/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/rnea_check.py ${CMAKE_CURRENT_BINARY_DIR}/rnea")
set_tests_properties(external_rnea_random PROPERTIES LABELS external TIMEOUT 300)
add_test(NAME external_check_urdf COMMAND ${client} check_urdf)
add_test(NAME external_pinocchio COMMAND ${client} pinocchio ${venvs}/venv-pin/bin/python)
add_test(NAME external_mujoco COMMAND ${client} mujoco ${venvs}/venv-pin/bin/python)
add_test(NAME external_hebi_py COMMAND ${client} hebi ${venvs}/venv-hebi/bin/python)
add_test(NAME external_html_view COMMAND ${client} html ${PROJECT_BINARY_DIR}/npm/node_modules ${MODSYNTH_CHROMIUM})
set_tests_properties(external_check_urdf external_pinocchio external_mujoco external_hebi_py external_html_view
                     PROPERTIES LABELS external TIMEOUT 600 FIXTURES_REQUIRED external_results)
