#pragma once
// Synthesis followed by planning, with automatic task refinement (beyond Campos et
// al. Sec. IV-E, where the user adds points by hand): when a segment between two
// targets cannot be connected, the midpoint of the two targets (moved out of any
// obstacle) becomes a via point between them, with a loose tolerance, and the design is
// synthesized again; a bounded number of rounds.
#include <vector>

#include <Eigen/Core>

#include "modsynth/plan/time_scaling.hpp"
#include "modsynth/plan/trajectory_planner.hpp"
#include "modsynth/results/result_file.hpp"
#include "modsynth/run/progress.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidate_search.hpp"

namespace modsynth::pipeline {

struct RefinementOptions {
  int max_rounds = 3;           ///< synthesis runs after the first
  double via_tolerance = 0.05;  ///< m, position tolerance of an added via point
  bool plan = true;             ///< false: the NLP's waypoints only, no planning
};

struct RefinedRun {
  synth::SearchSummary summary;           ///< of the synthesis run kept
  task::TaskSpec task;                    ///< the task that was solved (with via points)
  std::vector<int> original_target;       ///< per target of `task`: index in the input task, -1 for a via point
  std::vector<plan::PlannedTrajectory> trajectories;  ///< per design of summary (empty when not planned)
  std::vector<results::RefinementResult> rounds;
};

/// The waypoint path of a design, for the planner.
/// The design's path for the planner. A target that returns to another's joint state
/// (`returns`: target, the target it returns to, indices of the planned task) takes
/// that state, reached straight from the target before it.
plan::WaypointPath waypointPath(const synth::Design& design, const std::vector<task::CobraTask::Return>& returns = {});

/// The joint path written for a design: its planned trajectory's vertices, or without
/// one (null) the NLP's waypoints.
const std::vector<Eigen::VectorXd>& writtenPath(const synth::Design& design, const plan::PlannedTrajectory* trajectory);
/// That path timed within the design's speed, acceleration and (under the task's
/// gravity and payload, with the design's inverse dynamics) torque limits, continuous or
/// peak as the task's planning.torque_limit says: the motion file's rows, which the
/// effort ranking integrates too.
plan::TimedPath writtenMotion(const synth::Design& design, const plan::PlannedTrajectory* trajectory,
                              const task::TaskSpec& task);

RefinedRun synthesizeAndPlan(const task::TaskSpec& task, const scene::Scene& scene,
                             const synth::SearchStrategy& strategy, const synth::SynthOptions& synth_options,
                             const plan::PlanOptions& plan_options, const RefinementOptions& refine,
                             const run::ProgressFn& progress, const run::Termination& termination);

}  // namespace modsynth::pipeline
