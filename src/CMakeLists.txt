# The areas, bottom to top (docs/ARCHITECTURE.md). Each links only the areas below it,
# and each third-party library stays behind one area.
modsynth_embed_catalogs(${CMAKE_CURRENT_BINARY_DIR}/builtin_catalogs.cpp
  ${PROJECT_SOURCE_DIR}/data/catalogs/dh.yaml
  ${PROJECT_SOURCE_DIR}/data/catalogs/hebi-x.yaml)
modsynth_embed_three_js(${CMAKE_CURRENT_BINARY_DIR}/three_js.cpp "${MODSYNTH_THREE_JS}")

modsynth_area(math SOURCES math/rotation.cpp math/random_streams.cpp PUBLIC_LIBS Eigen3::Eigen)
modsynth_area(run SOURCES run/termination.cpp)
modsynth_area(model SOURCES model/carried_mass.cpp model/catalog.cpp model/chain.cpp model/chain_builder.cpp model/joint_range.cpp model/reach_bound.cpp
  model/module_interfaces.cpp AREAS math)
modsynth_area(task
  SOURCES task/yaml_value.cpp task/text_file.cpp task/whole_number.cpp task/catalog_reader.cpp task/task_reader.cpp task/cobra_task_reader.cpp task/module_set_reader.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/builtin_catalogs.cpp
  AREAS model PRIVATE_LIBS yaml-cpp)
modsynth_area(kinematics
  SOURCES kinematics/chain_workspace.cpp kinematics/forward_kinematics.cpp kinematics/jacobians.cpp
          kinematics/statics.cpp kinematics/link_inertia.cpp kinematics/newton_euler.cpp kinematics/chain_dynamics.cpp
  AREAS model)
modsynth_area(geometry
  SOURCES geometry/distance.cpp geometry/triangle_mesh.cpp geometry/collision_world.cpp
          geometry/signed_distance_field.cpp
  AREAS math PRIVATE_LIBS fcl assimp::assimp)
modsynth_area(scene SOURCES scene/scene.cpp AREAS task geometry)
modsynth_area(constraints SOURCES constraints/waypoint_model.cpp AREAS kinematics scene)
modsynth_area(synth
  SOURCES synth/design_problem.cpp synth/ipopt_solver.cpp synth/target_seeder.cpp synth/candidates.cpp synth/assembly_space.cpp
          synth/design.cpp synth/kinematic_twins.cpp synth/minima_tally.cpp synth/parallel.cpp synth/candidate_search.cpp synth/round_record.cpp synth/round_farm.cpp synth/round_store.cpp synth/multistart_search.cpp synth/genetic_search.cpp
          synth/task_generator.cpp synth/partial_task_generator.cpp synth/joint_merge.cpp synth/lagrangian_hessian.cpp
  AREAS constraints run PRIVATE_LIBS modsynth::ipopt NLopt::nlopt fmt::fmt Threads::Threads)
modsynth_area(plan
  SOURCES plan/motion_checker.cpp plan/segment_planner.cpp plan/trajectory_planner.cpp plan/time_scaling.cpp
  AREAS constraints run PRIVATE_LIBS modsynth::ompl)
modsynth_area(urdf SOURCES urdf/urdf_writer.cpp urdf/urdf_model.cpp
  AREAS kinematics geometry PRIVATE_LIBS modsynth::urdfdom console_bridge tinyxml fmt::fmt)
modsynth_area(hrdf SOURCES hrdf/hrdf_writer.cpp AREAS kinematics PRIVATE_LIBS fmt::fmt)
modsynth_area(verify SOURCES verify/design_check.cpp verify/motion_check.cpp AREAS urdf scene PRIVATE_LIBS fmt::fmt)
modsynth_area(results
  SOURCES results/result_file.cpp results/trajectory_csv.cpp results/design_svg.cpp results/xml_text.cpp results/output_folder.cpp results/cobra_solution.cpp
          results/parts_list.cpp results/design_view.cpp ${CMAKE_CURRENT_BINARY_DIR}/three_js.cpp
  AREAS kinematics scene urdf PRIVATE_LIBS nlohmann_json::nlohmann_json fmt::fmt)
modsynth_area(pipeline
  SOURCES pipeline/refinement.cpp pipeline/unreached_reason.cpp pipeline/task_solver.cpp pipeline/folder_check.cpp
          pipeline/pipeline.cpp pipeline/joint_elimination.cpp
  AREAS synth plan verify results hrdf PRIVATE_LIBS fmt::fmt)

modsynth_area(batch SOURCES batch/summary_log.cpp batch/batch_runner.cpp
  AREAS pipeline PRIVATE_LIBS nlohmann_json::nlohmann_json)

# Everything, for the CLI, the tests and the benchmarks.
add_library(modsynth_core INTERFACE)
target_link_libraries(modsynth_core INTERFACE modsynth_pipeline modsynth_batch)
add_library(modsynth::core ALIAS modsynth_core)
