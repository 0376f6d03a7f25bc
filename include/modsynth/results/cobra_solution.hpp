#pragma once
// A design of a CoBRA task as a CoBRA solution, design_K.cobra.json (docs/COBRA.md): the
// task's ID, the module sequence, the base's pose and the motion sampled at the task's
// time step, with the time of every goal.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/model/catalog.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::results {

/// `rows` (exact samples of a motion of constant acceleration from each row to the
/// next, at rest at every stop) sampled every `step` seconds: each stretch between two
/// stops is slowed by the least factor that makes its duration a whole number of steps
/// (velocities divide by the factor, accelerations by its square, so torques stay
/// between the motion's and the static ones), so every stop falls on a sample.
/// `stops`: increasing row indices; `stop_samples` gets each one's sample.
TrajectoryRows sampleAtStep(const TrajectoryRows& rows, const std::vector<int>& stops, double step,
                            std::vector<int>* stop_samples);

struct CobraSolutionInput {
  const task::CobraTask* task = nullptr;
  std::vector<std::string> modules;                        ///< the design's module sequence
  /// The catalog the modules are from: a Timor module set's connectors name the
  /// connections (other catalogs: "output" to "input").
  const model::Catalog* catalog = nullptr;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< the arm's base in the world
  const TrajectoryRows* rows = nullptr;                    ///< the design's motion
  /// The targets the motion reaches (their goals: task->goal_ids), in row order, and the
  /// motion's row of each; the task's pauses follow their targets.
  std::vector<int> goal_targets;
  std::vector<int> goal_rows;
  double computation_time = 0.0;  ///< s: the run's time (not reproducible, like result.json's)
};

/// The solution's JSON text. A pause holds the arm still (every q equal, dq and ddq 0)
/// from the sample of the last goal reached before it for its duration, rounded up to
/// whole steps; the motion goes on a step later.
std::string cobraSolutionJson(const CobraSolutionInput& in);

}  // namespace modsynth::results
