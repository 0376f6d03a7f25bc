#pragma once
// Solves a DesignProblem with Ipopt (MUMPS; Newton steps on LagrangianHessian). The Ipopt adapter
// is internal to src/synth/ipopt_solver.cpp. MUMPS is not thread-safe, so solves are
// serialized by a lock: callers may call this from any thread.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/synth/design_problem.hpp"

namespace modsynth::synth {

enum class NlpStatus {
  Solved,          ///< Ipopt's optimality tolerance met
  Acceptable,      ///< stopped at "acceptable" (the objective no longer improves)
  Infeasible,      ///< Ipopt found the problem locally infeasible
  IterationLimit,  ///< max_iterations spent
  Stopped,         ///< the run's termination (time limit or cancel) stopped it
  CallbackError,   ///< an evaluation threw; NlpResult::message says what
  Failed,          ///< any other Ipopt failure (ipopt_status says which)
  Kept,            ///< not run: a warm start's path held every row and was taken as it is
};
const char* to_string(NlpStatus status);

/// Ipopt's settings. Every budget counts work (iterations), so the answer does not
/// depend on the machine's speed; a Termination stops a solve early and says so.
struct NlpOptions {
  int max_iterations = 400;                   ///< Ipopt max_iter: the budget that shapes the answer
  /// Ipopt max_resto_iter: successive iterations in its restoration phase before the
  /// solve ends as at max_iter. On the exhaustive peg-in-hole run one solve spent 346 of
  /// its 400 iterations there at 1 s each (a regularization near 1e7, steps of 1e-9):
  /// 84 % of that run's Ipopt time; no solve that ended well took more than 20 in a row.
  int max_restoration_iterations = 50;
  /// Ipopt max_hessian_perturbation: the largest regularization of the Hessian tried
  /// for the KKT matrix's inertia (each try refactors it); past it Ipopt skips to its
  /// restoration phase. The objective is scaled to about 1 (scale_objective). 1e6
  /// instead of 1e10: the exhaustive peg-in-hole run's longest solve (400 iterations at
  /// 60 ms, regularizations up to 5e7) 24.8 -> 9.2 s, the run 222 -> 197 s with the same
  /// designs; the sweep's files byte-identical (bench/README.md).
  double max_hessian_perturbation = 1e6;
  double tolerance = 1e-5;                    ///< Ipopt tol (optimality)
  /// Ipopt constr_viol_tol and acceptable_constr_viol_tol. Rows are in m, N m or
  /// scaled to about 1; this is the slack WaypointRows::allHold grants.
  double constraint_tolerance = constraints::kRowSlack;
  /// "Acceptable" stop: within acceptable_tol for acceptable_iter iterations, or the
  /// objective changing by less than acceptable_obj_change_tol. The design is feasible
  /// long before the path objective is polished (measured in docs/ARCHITECTURE.md).
  /// 15 (Ipopt's default) instead of 5: at 5 two sweep tasks stopped `acceptable` one
  /// iteration before Ipopt's optimality test held; at 15 every NLP of the 96 ends
  /// `solved`, the other 94 tasks' files byte-identical (bench/README.md).
  double acceptable_tolerance = 1e-2;
  int acceptable_iterations = 15;
  double acceptable_objective_change = 1e-4;
  /// Scale the objective to about 1 at the start (obj_scaling_factor = 1 / max(1,
  /// |f(x0)|)), so `tolerance` means the same on every task.
  bool scale_objective = true;
  /// Newton steps on the Lagrangian's Hessian (LagrangianHessian); false: Ipopt's
  /// limited-memory quasi-Newton approximation.
  bool newton = true;
  /// x0 is already a solution of a problem with fewer rows: keep x0 where it is
  /// (bound_push, bound_frac) instead of the interior it is pushed to by default.
  bool warm = false;
  int print_level = 0;  ///< Ipopt print_level (0: silent); the CLI reads MODSYNTH_IPOPT_PRINT
  /// Threads for the Hessian's evaluations (LagrangianHessian); Ipopt itself runs on the
  /// calling thread. The answer does not depend on it.
  int threads = 1;
  bool IsValid(std::string* why) const;
};

struct NlpResult {
  NlpStatus status = NlpStatus::Failed;
  int ipopt_status = 0;  ///< Ipopt's ApplicationReturnStatus, kept beside the mapped one
  std::string message;   ///< for CallbackError: the exception's text
  Eigen::VectorXd x;  ///< Ipopt's last iterate
  double objective = 0.0;
  /// The evaluated point with the lowest objective among those where every row holds
  /// within constraint_tolerance (empty if none): an answer when Ipopt stops on an
  /// infeasible iterate (at its iteration budget, say).
  Eigen::VectorXd best_feasible;
  int iterations = 0;
  bool ok() const { return status == NlpStatus::Solved || status == NlpStatus::Acceptable; }
};

/// `on_iteration`, when given, is called after every Ipopt iteration (a progress line:
/// one solve can take minutes); it does not change the solve.
NlpResult solveNlp(const DesignProblem& problem, const Eigen::VectorXd& x0, const NlpOptions& options,
                   const run::Termination& termination, const std::function<void()>& on_iteration = {});

}  // namespace modsynth::synth
