#pragma once
// The whole trajectory of a design: every segment between consecutive targets planned
// (planSegment), joined, and timed so that no joint exceeds its catalog speed.
#include <vector>

#include <Eigen/Core>

#include "modsynth/plan/segment_planner.hpp"
#include "modsynth/synth/synthesizer.hpp"

namespace modsynth::plan {

struct PlannedTrajectory {
  std::vector<Eigen::VectorXd> states;  ///< start to end; targets are exact rows
  std::vector<double> times;            ///< s, same length as states
  std::vector<int> target_rows;         ///< row of each target in states
  std::vector<SegmentPlan> segments;    ///< one per pair of consecutive targets
  bool ok() const;
};

/// Plans `design` (found for `task`) through its targets in order, within
/// `time_budget` seconds in all (no segment gets more than options.time_per_segment;
/// segments left when the budget is spent fail without planning).
PlannedTrajectory planTrajectory(const task::TaskSpec& task, const synth::Design& design, const PlanOptions& options,
                                 double time_budget = 1e9);

/// Times for a piecewise-linear joint path: each motion takes as long as its slowest
/// joint needs at its speed limit (1 rad/s for joints without one).
std::vector<double> timeParametrize(const std::vector<Eigen::VectorXd>& states, const model::Chain& chain);

}  // namespace modsynth::plan
