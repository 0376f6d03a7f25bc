include(GoogleTest)

# One executable per area, linked against that area only (and what it links), so a
# test sees the layers as the library does. Each test file says what it proves in its
# test names.
function(modsynth_test name area)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE modsynth::${area} modsynth::task GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MODSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  modsynth_executable_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

modsynth_test(model_test kinematics model/carried_mass_test.cpp model/chain_builder_test.cpp model/joint_range_test.cpp
  model/module_interfaces_test.cpp)
modsynth_test(task_test kinematics task/task_reader_test.cpp task/cobra_task_reader_test.cpp task/module_set_reader_test.cpp)
modsynth_test(kinematics_test kinematics
  kinematics/forward_kinematics_test.cpp
  kinematics/jacobians_test.cpp
  kinematics/statics_test.cpp
  kinematics/dynamics_test.cpp)
modsynth_test(geometry_test geometry geometry/distance_test.cpp geometry/signed_distance_field_test.cpp
  geometry/collision_world_test.cpp)
modsynth_test(synth_test synth synth/design_problem_test.cpp synth/nlp_solver_test.cpp synth/candidate_search_test.cpp synth/candidates_test.cpp synth/assembly_space_test.cpp
  synth/target_seeder_test.cpp synth/position_polytope_test.cpp
  synth/joint_merge_test.cpp synth/parallel_test.cpp synth/round_record_test.cpp synth/kinematic_twins_test.cpp)
target_include_directories(synth_test PRIVATE ${PROJECT_SOURCE_DIR}/src/synth)  # parallel.hpp is internal to synth
modsynth_test(urdf_test urdf urdf/urdf_roundtrip_test.cpp)
modsynth_test(plan_test verify plan/planning_test.cpp plan/motion_checker_test.cpp plan/time_scaling_test.cpp verify/motion_check_test.cpp)
target_link_libraries(plan_test PRIVATE modsynth::plan)
modsynth_test(pipeline_test pipeline pipeline/pipeline_test.cpp pipeline/joint_elimination_test.cpp
  results/result_file_test.cpp results/design_pictures_test.cpp results/output_folder_test.cpp results/cobra_solution_test.cpp)

add_executable(dependencies_test deps/dependencies_link_test.cpp)
target_link_libraries(dependencies_test PRIVATE GTest::gtest GTest::gtest_main modsynth::ipopt NLopt::nlopt fcl
                      modsynth::ompl modsynth::urdfdom assimp::assimp)
gtest_discover_tests(dependencies_test DISCOVERY_TIMEOUT 60)

add_subdirectory(regression)
add_subdirectory(external)

# The mutation fuzzer (tests/fuzz/fuzz_driver.cpp): a short, fixed budget in every build
# (label fuzz); .ci/run gives it a larger one under ASan/UBSan.
add_executable(fuzz_driver fuzz/fuzz_driver.cpp)
target_link_libraries(fuzz_driver PRIVATE modsynth::core)
modsynth_executable_options(fuzz_driver)
add_test(NAME fuzz_smoke COMMAND fuzz_driver ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus
                                 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work --tasks 300 --meshes 200 --catalogs 200 --lists 100 --verify 40 --synth 3)
set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
