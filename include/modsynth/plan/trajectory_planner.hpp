#pragma once
// The whole trajectory of a design: every segment between consecutive targets planned
// (planSegment) and joined into one path of vertices (plan/time_scaling.hpp times it).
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
  std::vector<Eigen::VectorXd> states;  ///< vertices, start to end; targets are exact vertices
  std::vector<int> target_rows;         ///< vertex of each target in states
  std::vector<SegmentPlan> segments;    ///< one per pair of consecutive targets
  bool ok() const;
  bool stopped() const;  ///< some segment was cut short by the termination
};

/// Plans `path` (a design found for `task`) through its targets in order. Segment i
/// draws its random numbers from streamSeed(rng_seed, stream, i), so the segments a
/// plan has in common with another of the same streams are the same. Segments left when
/// the termination stops fail without planning; with `stop_at_failure`, so do the
/// segments after the first that fails (a design's probe: does it plan at all?).
PlannedTrajectory planTrajectory(const task::TaskSpec& task, const scene::Scene& scene, const WaypointPath& path,
                                 const PlanOptions& options, const run::Termination& termination,
                                 std::uint64_t rng_seed, std::uint64_t stream, bool stop_at_failure = false);

}  // namespace modsynth::plan
