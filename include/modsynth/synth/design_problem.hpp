#pragma once
// The NLP of Whitman & Choset (Sec. III, Eq. 1): one problem over the design vector d
// and the joint angles of every waypoint,
//   x = [d (m); theta_0 (n); ...; theta_{W-1} (n)],
// with the rows of the WaypointModel at every waypoint, and the objective
//   w_path sum |p_k - p_k+1|^2 + w_joints sum (1 - cos(theta_k - theta_k+1))
//   + w_torque sum |tau_k|^2 + w_length sum(link lengths)          (Eq. 5, 6, 8)
// Waypoint k = i (w + 1) is target i; the w waypoints between targets are intermediate.
// The constraint Jacobian is sparse: a waypoint's rows touch only d and its own theta.
// Rows that depend on d alone (WaypointModel::numPathRows(false) leaves them out) are
// stated once, at waypoint 0.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "modsynth/constraints/waypoint_model.hpp"

namespace modsynth::synth {

struct ProblemWorkspace;

class DesignProblem {
 public:
  explicit DesignProblem(const constraints::WaypointModel& model);

  /// This problem with only the clearance rows whose slack at x is below `near` (m), or
  /// that `extra` names, kept; every target and torque row stays. The NLP solves the
  /// smaller problem (Ipopt's cost grows with the rows, most of which are far from
  /// their bounds) and the caller checks the full one. A target whose tool lies at x
  /// inside the polytope inscribed in its position ball (and did in `extra`) keeps its
  /// position slabs at the polytope's bound instead of the ball row: linear rows, a
  /// tighter set (constraints::kPositionSlabs).
  DesignProblem nearRows(const Eigen::VectorXd& x, double near, const DesignProblem* extra = nullptr) const;

  const constraints::WaypointModel& model() const { return model_; }
  int numJoints() const { return n_; }
  int numDesign() const { return m_; }
  int numWaypoints() const { return W_; }
  int numVariables() const { return m_ + W_ * n_; }
  int numConstraints() const { return row_offset_.back(); }
  int numJacobianNonzeros() const { return numConstraints() * (m_ + n_); }
  /// Whether row r of the model's rows at waypoint k is one of this problem's.
  bool keeps(int k, int r) const;
  /// Target index of waypoint k, or -1 for an intermediate waypoint.
  int waypointTarget(int k) const { return waypoint_target_[k]; }
  int targetWaypoint(int i) const { return i * (per_gap_ + 1); }

  void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// (row, column) of every Jacobian nonzero, in the order evaluate() writes them.
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const;

  struct Evaluation {
    double f = 0.0;
    Eigen::VectorXd grad;  ///< numVariables
    Eigen::VectorXd g;     ///< numConstraints
    Eigen::VectorXd jac;   ///< numJacobianNonzeros, in jacobianStructure order
  };
  void evaluate(const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const;
  /// The same where x differs from the point `ws` and `out` were last evaluated at only
  /// in the joints of the waypoints `moved` names (one flag per waypoint): their rows are
  /// computed again, the others' kept, and the objective summed afresh.
  void evaluateMoved(const Eigen::VectorXd& x, const std::vector<char>& moved, ProblemWorkspace& ws,
                     Evaluation& out) const;

  /// Largest violation of a constraint bound or a joint's bound at x (0 when every row
  /// holds and every joint lies in its range): a warm start's moved path may leave them.
  double maxViolation(const Eigen::VectorXd& x, ProblemWorkspace& ws) const;

  /// The point x through given target configurations: each wrapped to within pi of
  /// the previous one (inside the joint bounds), the waypoints between them on the
  /// straight joint-space line.
  Eigen::VectorXd pathThrough(const Eigen::VectorXd& d, const std::vector<Eigen::VectorXd>& target_q) const;

  Eigen::VectorXd design(const Eigen::VectorXd& x) const { return x.head(m_); }
  Eigen::VectorXd joints(const Eigen::VectorXd& x, int k) const { return x.segment(m_ + k * n_, n_); }
  /// The point with design d and joint angles waypoints[k] at waypoint k (what design()
  /// and joints() read back).
  Eigen::VectorXd point(const Eigen::VectorXd& d, const std::vector<Eigen::VectorXd>& waypoints) const;

 private:
  const constraints::WaypointModel& model_;
  int n_, m_, W_, per_gap_;
  std::vector<int> waypoint_target_;
  std::vector<int> row_offset_;  // W + 1 entries
  // Per waypoint, the model's rows kept (indices into WaypointModel::evaluate's rows);
  // empty: all of them.
  std::vector<std::vector<int>> kept_;
  // Whether waypoint k's target position is held to the polytope: nearRows drops its
  // ball row then, and only then (every other target row is kept).
  bool inPolytope(int k) const {
    return !kept_.empty() && waypoint_target_[k] >= 0 && !keeps(k, constraints::kPositionBallRow);
  }
  // Row r's bounds at waypoint k, from the model's `rows` just evaluated there.
  std::pair<double, double> bounds(int k, int r, const constraints::WaypointRows& rows) const;
  int modelRows(int k) const;  // the model's rows at waypoint k
  void layRows();
  void evaluateWaypoint(int k, const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const;
  void sumObjective(const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const;
};

/// Per-thread scratch for DesignProblem::evaluate.
struct ProblemWorkspace {
  explicit ProblemWorkspace(const DesignProblem& problem);
  constraints::WaypointWorkspace wp;
  std::vector<Eigen::Vector3d> tool;                               // per waypoint
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> tool_Jq, tool_Jd;
  std::vector<Eigen::VectorXd> tau;
  std::vector<Eigen::MatrixXd> tau_q, tau_d;
  // Scratch of the objective's sums, sized once (the sums ran for every evaluation).
  Eigen::VectorXd dq, sin_dq;
  Eigen::Matrix<double, 3, Eigen::Dynamic> dJd;
};

}  // namespace modsynth::synth
