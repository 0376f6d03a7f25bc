#include "modsynth/plan/trajectory_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace modsynth::plan {

bool PlannedTrajectory::ok() const {
  return std::all_of(segments.begin(), segments.end(), [](const SegmentPlan& s) { return s.ok(); });
}

std::vector<double> timeParametrize(const std::vector<Eigen::VectorXd>& states, const model::Chain& chain) {
  std::vector<double> t(states.size(), 0.0);
  for (std::size_t k = 1; k < states.size(); ++k) {
    double dt = 0.0;
    for (int j = 0; j < chain.numJoints(); ++j) {
      const double v = chain.joints[j].max_speed > 0.0 ? chain.joints[j].max_speed : 1.0;
      dt = std::max(dt, std::abs(states[k][j] - states[k - 1][j]) / v);
    }
    t[k] = t[k - 1] + dt;
  }
  return t;
}

PlannedTrajectory planTrajectory(const task::TaskSpec& task, const synth::Design& design, const PlanOptions& options,
                                 double time_budget) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Paths are checked against the true clearance: the solver's 0.2 mm margin would
  // leave targets on its active bounds with no slack at all.
  synth::Margins margins;
  margins.clearance = 0.0;
  const synth::WaypointModel model(design.chain, task, margins);
  const MotionChecker checker(model, design.d);
  PlannedTrajectory out;
  const auto& tw = design.target_waypoint;
  out.states.push_back(design.waypoints[tw.front()]);
  out.target_rows.push_back(0);
  Eigen::VectorXd start = design.waypoints[tw.front()];
  for (std::size_t i = 0; i + 1 < tw.size(); ++i) {
    // After a wrapped goal the NLP's waypoints no longer join up: plan from where we are.
    const bool on_nlp_path = (start - design.waypoints[tw[i]]).norm() < 1e-12;
    const std::vector<Eigen::VectorXd> via =
        on_nlp_path ? std::vector<Eigen::VectorXd>(design.waypoints.begin() + tw[i] + 1, design.waypoints.begin() + tw[i + 1])
                    : std::vector<Eigen::VectorXd>{};
    PlanOptions budgeted = options;
    budgeted.time_per_segment = std::min(options.time_per_segment, time_budget - elapsed());
    SegmentPlan seg;
    if (budgeted.time_per_segment > 0.0) seg = planSegment(checker, start, design.waypoints[tw[i + 1]], via, budgeted);
    start = seg.ok() ? seg.path.back() : design.waypoints[tw[i + 1]];
    if (seg.ok())
      out.states.insert(out.states.end(), seg.path.begin() + 1, seg.path.end());
    else  // keep the NLP's waypoints so the file still shows the intended path
      out.states.insert(out.states.end(), design.waypoints.begin() + tw[i] + 1, design.waypoints.begin() + tw[i + 1] + 1);
    out.target_rows.push_back(static_cast<int>(out.states.size()) - 1);
    out.segments.push_back(std::move(seg));
  }
  out.times = timeParametrize(out.states, design.chain);
  return out;
}

}  // namespace modsynth::plan
