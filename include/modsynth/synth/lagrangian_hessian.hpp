#pragma once
// The Hessian of a DesignProblem's Lagrangian, sigma f(x) + lambda . g(x), for Ipopt's
// Newton steps (its quasi-Newton alternative took ~100 iterations of several
// linear solves each on a 3-joint task). Forward differences of the analytic gradient,
// numDesign() + 3 numJoints() evaluations per Hessian whatever the number of waypoints:
// a waypoint's rows touch only d and its own joints and the objective couples
// neighbouring waypoints only, so joint j of every third waypoint moves at once (their
// columns do not overlap, and only those waypoints are evaluated again) and each design
// variable moves alone. The evaluations are independent: with `threads` > 1 they run in
// parallel, each on its thread's scratch, with the same bits as on one thread.
#include <vector>

#include <Eigen/Core>

#include "modsynth/synth/design_problem.hpp"

namespace modsynth::synth {

class LagrangianHessian {
 public:
  explicit LagrangianHessian(const DesignProblem& problem, int threads = 1);

  /// The lower triangle's nonzeros: row[e] >= col[e], in values() order.
  int numNonzeros() const { return static_cast<int>(row_.size()); }
  const std::vector<int>& rows() const { return row_; }
  const std::vector<int>& cols() const { return col_; }

  /// Fills `out` (numNonzeros) at x from the caller's evaluation there
  /// (`problem.evaluate(x, at_ws, at)`, which Ipopt's adapter has made for the iterate's
  /// constraints). Throws what DesignProblem::evaluate throws.
  void values(const Eigen::VectorXd& x, const ProblemWorkspace& at_ws, const DesignProblem::Evaluation& at,
              double sigma, const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::Ref<Eigen::VectorXd> out);

 private:
  // sigma grad f + J^T lambda from one evaluation. With `at` (the evaluation at x, when e
  // is at a moved point), a Jacobian entry that changed by more than `kink` keeps its
  // value at x: its row's gradient jumps there (a closest point switching between the
  // ends of a segment parallel to a face), and a difference across the jump is no
  // curvature but |jump| / step, which Ipopt can only answer by regularizing.
  void lagrangianGradient(const DesignProblem::Evaluation& e, double sigma,
                          const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::VectorXd& out,
                          const DesignProblem::Evaluation* at = nullptr, double kink = 0.0) const;
  // Larger than any smooth row's curvature (rows in m, N m or scaled to about 1, over
  // m and rad), far below a jump's |jump| / step (step about 1e-8).
  static constexpr double kKinkCurvature = 1e5;

  const DesignProblem& problem_;
  std::vector<int> jac_row_, jac_col_;
  std::vector<std::vector<int>> groups_;  // the variables each evaluation moves
  std::vector<std::vector<char>> moved_;  // per group: the waypoints it moves (empty: d moved)
  std::vector<int> row_, col_;
  std::vector<int> group_of_entry_;       // which evaluation gives entry e (its column moved)
  // One thread's scratch: the moved point and its evaluation (a joint group's point is
  // evaluated only at the waypoints it moved, DesignProblem::evaluateMoved, from a copy
  // of the evaluation at x).
  struct Scratch {
    explicit Scratch(const DesignProblem& problem) : ws(problem) {}
    ProblemWorkspace ws;
    DesignProblem::Evaluation eval;
    Eigen::VectorXd gradient, xp;
  };
  std::vector<Scratch> scratch_;  // one per thread
  Eigen::VectorXd base_, moved_x_, step_;
  Eigen::MatrixXd diff_;  // column g: the gradient's change per unit step of group g
};

}  // namespace modsynth::synth
