#pragma once
// Synthesis followed by planning, with automatic task refinement (beyond Campos et
// al. Sec. IV-E, where the user adds points by hand): when a segment between two
// targets cannot be connected, the tool point of the closest state the planner reached
// (or the midpoint of the two targets) becomes a via point between them, with a loose
// tolerance, and the design is synthesized again; a bounded number of rounds.
#include <atomic>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/plan/trajectory_planner.hpp"
#include "modsynth/synth/synthesizer.hpp"

namespace modsynth::plan {

struct RefineOptions {
  int max_rounds = 3;           ///< synthesis runs after the first
  double via_tolerance = 0.05;  ///< m, position tolerance of an added via point
  bool plan = true;             ///< false: waypoints only, no planning
  bool genetic_baseline = false;  ///< synthesize with Campos et al.'s GA instead of the NLP
};

struct RefinementRound {
  int round = 0;
  int failed_segments = 0;
  std::vector<Eigen::Vector3d> added;  ///< via points added after this round
  std::string note;                    ///< why the refinement stopped here, if it did early
};

struct PipelineResult {
  synth::SynthSummary summary;            ///< of the synthesis run kept; time_s is the whole run
  task::TaskSpec task;                    ///< the task that was solved (with via points)
  std::vector<int> original_target;       ///< per target of `task`: index in the input task, -1 for a via point
  std::vector<PlannedTrajectory> trajectories;  ///< per design of summary
  std::vector<RefinementRound> rounds;
  bool trajectory_ok = false;
};

PipelineResult synthesizeAndPlan(const task::TaskSpec& task, const synth::SynthOptions& synth_options,
                                 const PlanOptions& plan_options, const RefineOptions& refine,
                                 const synth::ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace modsynth::plan
