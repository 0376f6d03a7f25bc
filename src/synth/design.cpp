#include "modsynth/synth/design.hpp"

namespace modsynth::synth {

std::vector<int> reachedTargets(const DesignProblem& p, const Eigen::VectorXd& x, ProblemWorkspace& ws) {
  std::vector<int> out;
  const auto& targets = p.model().task().targets;
  for (int i = 0; i < static_cast<int>(targets.size()); ++i) {
    p.model().evaluate(ws.wp, p.joints(x, p.targetWaypoint(i)), p.design(x), &targets[i], false);
    if (ws.wp.rows.allHold(constraints::kRowSlack)) out.push_back(i);
  }
  return out;
}

Design makeDesign(const Candidate& c, const model::Chain& chain, const DesignProblem& p, const Eigen::VectorXd& x,
                  ProblemWorkspace& ws) {
  Design d;
  d.candidate = c;
  d.chain = chain;
  d.d = p.design(x);
  for (int k = 0; k < p.numWaypoints(); ++k) d.waypoints.push_back(p.joints(x, k));
  for (std::size_t i = 0; i < p.model().task().targets.size(); ++i) d.target_waypoint.push_back(p.targetWaypoint(int(i)));
  d.reached = reachedTargets(p, x, ws);
  DesignProblem::Evaluation e;
  p.evaluate(x, ws, e);
  d.objective = e.f;
  return d;
}

bool betterPartial(const Design& a, const Design& b) {
  if (a.reached.size() != b.reached.size()) return a.reached.size() > b.reached.size();
  if (a.chain.numJoints() != b.chain.numJoints()) return a.chain.numJoints() < b.chain.numJoints();
  return a.cost < b.cost;
}

std::vector<int> unreachedTargets(const std::vector<Design>& designs, int targets) {
  std::vector<bool> hit(targets, false);
  for (const auto& d : designs)
    for (int i : d.reached) hit[i] = true;
  std::vector<int> out;
  for (int i = 0; i < targets; ++i)
    if (!hit[i]) out.push_back(i);
  return out;
}

}  // namespace modsynth::synth
