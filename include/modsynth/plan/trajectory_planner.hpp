#pragma once
// The whole trajectory of a design: every segment between consecutive targets planned
// (planSegment), joined, and timed so that no joint exceeds its catalog speed.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"
#include "modsynth/plan/segment_planner.hpp"
#include "modsynth/scene/scene.hpp"

namespace modsynth::plan {

/// A design's joint path as the search left it: joint angles at every waypoint, the
/// targets among them.
struct WaypointPath {
  const model::Chain* chain = nullptr;
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> waypoints;
  std::vector<int> target_waypoint;  ///< waypoint index of each target
};

struct PlannedTrajectory {
  std::vector<Eigen::VectorXd> states;  ///< start to end; targets are exact rows
  std::vector<double> times;            ///< s, same length as states
  std::vector<int> target_rows;         ///< row of each target in states
  std::vector<SegmentPlan> segments;    ///< one per pair of consecutive targets
  bool ok() const;
  bool stopped() const;  ///< some segment was cut short by the termination
};

/// Plans `path` (a design found for `task`) through its targets in order. Segment i
/// draws its random numbers from streamSeed(rng_seed, stream, i). Segments left when
/// the termination stops fail without planning.
PlannedTrajectory planTrajectory(const task::TaskSpec& task, const scene::Scene& scene, const WaypointPath& path,
                                 const PlanOptions& options, const run::Termination& termination,
                                 std::uint64_t rng_seed, std::uint64_t stream);

/// Times for a piecewise-linear joint path: each motion takes as long as its slowest
/// joint needs at its speed limit (1 rad/s for joints without one).
std::vector<double> timeParametrize(const std::vector<Eigen::VectorXd>& states, const model::Chain& chain);

}  // namespace modsynth::plan
