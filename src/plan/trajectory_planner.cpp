#include "modsynth/plan/trajectory_planner.hpp"

#include <algorithm>
#include <cmath>

#include "modsynth/math/random_streams.hpp"

namespace modsynth::plan {

bool PlannedTrajectory::ok() const {
  return std::all_of(segments.begin(), segments.end(), [](const SegmentPlan& s) { return s.ok(); });
}

bool PlannedTrajectory::stopped() const {
  return std::any_of(segments.begin(), segments.end(), [](const SegmentPlan& s) { return s.stopped; });
}

PlannedTrajectory planTrajectory(const task::TaskSpec& task, const scene::Scene& scene, const WaypointPath& path,
                                 const PlanOptions& options, const run::Termination& termination,
                                 std::uint64_t rng_seed, std::uint64_t stream, bool stop_at_failure) {
  // Paths are checked against the true clearance: the solver's 0.2 mm margin would
  // leave targets on its active bounds with no slack at all.
  constraints::Margins margins;
  margins.clearance = 0.0;
  const constraints::WaypointModel model(*path.chain, task, scene, margins);
  const MotionChecker checker(model, path.d);
  PlannedTrajectory out;
  const auto& tw = path.target_waypoint;
  const auto& wp = path.waypoints;
  out.states.push_back(wp[tw.front()]);
  out.target_rows.push_back(0);
  Eigen::VectorXd start = wp[tw.front()];
  for (std::size_t i = 0; i + 1 < tw.size(); ++i) {
    // After a wrapped goal the NLP's waypoints no longer join up: plan from where we are.
    const bool on_nlp_path = (start - wp[tw[i]]).norm() < 1e-12;
    const std::vector<Eigen::VectorXd> via =
        on_nlp_path ? std::vector<Eigen::VectorXd>(wp.begin() + tw[i] + 1, wp.begin() + tw[i + 1])
                    : std::vector<Eigen::VectorXd>{};
    SegmentPlan seg;
    if (termination.stop()) {
      seg.stopped = true;
    } else if (stop_at_failure && !out.ok()) {
      // failed without planning, like a segment the termination cut
    } else {
      seg = planSegment(checker, start, wp[tw[i + 1]], via, options, termination,
                        math::streamSeed(rng_seed, stream, i));
    }
    start = seg.ok() ? seg.path.back() : wp[tw[i + 1]];
    if (seg.ok())
      out.states.insert(out.states.end(), seg.path.begin() + 1, seg.path.end());
    else  // keep the NLP's waypoints so the file still shows the intended path
      out.states.insert(out.states.end(), wp.begin() + tw[i] + 1, wp.begin() + tw[i + 1] + 1);
    out.target_rows.push_back(static_cast<int>(out.states.size()) - 1);
    out.segments.push_back(std::move(seg));
  }
  return out;
}

}  // namespace modsynth::plan
