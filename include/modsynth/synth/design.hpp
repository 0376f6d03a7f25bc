#pragma once
// A design found by a search: the candidate, its chain, the design vector, the joint
// angles at every waypoint and which targets its rows say it reaches.
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/design_problem.hpp"
#include "modsynth/synth/nlp_solver.hpp"

namespace modsynth::synth {

struct Design {
  Candidate candidate;
  model::Chain chain;
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> waypoints;  ///< joint angles at every waypoint
  std::vector<int> target_waypoint;        ///< waypoint index of each target
  std::vector<int> reached;                ///< targets whose rows all hold
  double cost = 0.0;  ///< the strategy's residual of the start it came from (0 when feasible)
  /// The NLP's objective at the design (the task's `objective` weights): how designs
  /// with the same number of joints are ranked.
  double objective = 0.0;
  NlpStatus nlp_status = NlpStatus::Failed;
  int ipopt_status = 0;
  bool optimized = false;  ///< the NLP converged; otherwise the seeded path is kept
  bool from_seed = false;  ///< it came from SynthOptions::seed (not a drawn start)
  /// Every row holds at every waypoint; false: only at the targets, and the waypoints
  /// between them are a seed for the planner (a plate across the straight motion).
  bool path_holds = true;
};

/// The targets whose own rows and every path row hold at their waypoints at point x.
std::vector<int> reachedTargets(const DesignProblem& problem, const Eigen::VectorXd& x, ProblemWorkspace& ws);

/// The design at point x of `problem` (made for candidate `c` and its chain), with the
/// targets whose own rows and path rows all hold at their waypoints.
Design makeDesign(const Candidate& c, const model::Chain& chain, const DesignProblem& problem, const Eigen::VectorXd& x,
                  ProblemWorkspace& ws);

/// Whether `a` is a better partial answer than `b`: more targets reached, then fewer
/// joints, then a lower cost (Campos et al. Problem 2's order).
bool betterPartial(const Design& a, const Design& b);

/// Indices of the targets no design in `designs` reaches.
std::vector<int> unreachedTargets(const std::vector<Design>& designs, int targets);

}  // namespace modsynth::synth
