modsynth_embed_catalogs(${CMAKE_CURRENT_BINARY_DIR}/builtin_catalogs.cpp
  ${PROJECT_SOURCE_DIR}/data/catalogs/dh.yaml
  ${PROJECT_SOURCE_DIR}/data/catalogs/hebi-x.yaml)

add_library(modsynth_core
  model/catalog.cpp
  model/chain.cpp
  model/chain_builder.cpp
  kinematics/chain_workspace.cpp
  kinematics/forward_kinematics.cpp
  kinematics/jacobians.cpp
  kinematics/statics.cpp
  geometry/distance.cpp
  geometry/signed_distance_field.cpp
  geometry/mesh_bvh.cpp
  synth/waypoint_model.cpp
  synth/design_problem.cpp
  synth/ipopt_solver.cpp
  synth/target_seeder.cpp
  synth/candidates.cpp
  synth/synthesizer.cpp
  synth/task_generator.cpp
  synth/genetic_baseline.cpp
  io/urdf_writer.cpp
  io/urdf_model.cpp
  geometry/obstacle_set.cpp
  verify/design_check.cpp
  plan/motion_checker.cpp
  plan/segment_planner.cpp
  plan/trajectory_planner.cpp
  plan/refine.cpp
  io/result_json.cpp
  io/trajectory_csv.cpp
  io/design_svg.cpp
  task/yaml_value.cpp
  task/catalog_reader.cpp
  task/task_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_catalogs.cpp)
add_library(modsynth::core ALIAS modsynth_core)
target_include_directories(modsynth_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(modsynth_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp assimp::assimp modsynth::ipopt fmt::fmt Threads::Threads modsynth::urdfdom tinyxml fcl nlohmann_json::nlohmann_json modsynth::ompl NLopt::nlopt)
modsynth_set_warnings(modsynth_core)
