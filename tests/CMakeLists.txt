include(GoogleTest)

# One executable per area; each test file says what it proves in its test names.
function(modsynth_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE modsynth::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MODSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  modsynth_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

modsynth_test(kinematics_test
  kinematics/forward_kinematics_test.cpp
  kinematics/jacobians_test.cpp
  kinematics/statics_test.cpp)
modsynth_test(geometry_test geometry/distance_test.cpp geometry/signed_distance_field_test.cpp)
modsynth_test(synth_test synth/design_problem_test.cpp synth/synthesizer_test.cpp synth/candidates_test.cpp)
modsynth_test(io_test io/urdf_roundtrip_test.cpp)
modsynth_test(plan_test plan/planning_test.cpp)
modsynth_test(model_test model/chain_builder_test.cpp)
modsynth_test(task_test task/task_reader_test.cpp)

add_executable(dependencies_test deps/dependencies_link_test.cpp)
target_link_libraries(dependencies_test PRIVATE GTest::gtest GTest::gtest_main modsynth::ipopt NLopt::nlopt fcl
                      modsynth::ompl modsynth::urdfdom assimp::assimp)
gtest_discover_tests(dependencies_test DISCOVERY_TIMEOUT 60)

add_subdirectory(regression)
