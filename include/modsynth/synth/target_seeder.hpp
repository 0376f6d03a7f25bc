#pragma once
// The first stage of every start: Levenberg-Marquardt least squares over the design d
// and the configurations at the targets only (Campos et al.'s reachability problem).
// Residuals: position error / tolerance, tip-axis or rotation error / angle tolerance,
// and hinges max(0, violation) of the torque and clearance rows at each target, and of
// the limits of limited joints (model/joint_range.hpp, by whole turns). Design bounds are
// kept by projection. A start costs a millisecond or less, so hundreds run
// per second per core; the NLP then polishes the ones that reach every target.
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/run/termination.hpp"

namespace modsynth::synth {

struct SeedOptions {
  int max_iterations = 150;
  /// Weight of a 1 m clearance violation relative to a 1 m position error.
  double clearance_weight = 1.0;
  /// Weight of a torque violation, per unit of continuous torque.
  double torque_weight = 1.0;
  /// Weight of an angle past a joint's limits, per radian (as an angle error is weighed
  /// against a tolerance of a degree).
  double joint_limit_weight = 180.0 / M_PI;
};

/// One target's rows of the seeder's Jacobian, those with a gradient only: its target
/// rows and the hinges that are active (an inactive hinge's row is zero, and the LM
/// step's normal equations would only multiply those zeros).
struct SeedJacobianBlock {
  Eigen::MatrixXd J;          ///< rows() in use x (numDesign + numJoints): columns [d | q_i]
  std::vector<int> residual;  ///< the residual index of each row, increasing
  int rows() const { return static_cast<int>(residual.size()); }  ///< J keeps its capacity
};

struct SeedResult {
  double cost = 0.0;          ///< half the sum of squared residuals
  bool feasible = false;      ///< every target row and hinge holds at its margin
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> q;  ///< one configuration per target
  int iterations = 0;
};

class TargetSeeder {
 public:
  TargetSeeder(const constraints::WaypointModel& model, SeedOptions options = {});

  /// Runs LM from (d0, q0); q0 has one configuration per target. Stops early (with the
  /// point reached so far) when `termination` says so.
  SeedResult run(const Eigen::VectorXd& d0, const std::vector<Eigen::VectorXd>& q0, constraints::WaypointWorkspace& ws,
                 const run::Termination& termination) const;

  int numResiduals() const { return residuals_; }
  /// Index of the first residual of target i (its rows run to the next target's).
  int firstResidual(int target) const { return target == T_ ? residuals_ : target_offset_.at(target); }

  /// Residuals at z = [d; q_0; ...] and, with `J`, the Jacobian as one block per target
  /// (its rows touch only d and that target's q: columns [d | q_i]); every residual not
  /// in a block has a zero gradient. Returns whether every row holds.
  bool residuals(const Eigen::VectorXd& z, constraints::WaypointWorkspace& ws, Eigen::VectorXd& r,
                 std::vector<SeedJacobianBlock>* J) const;

 private:
  const constraints::WaypointModel& model_;
  SeedOptions options_;
  int n_, m_, T_;
  int residuals_ = 0;
  std::vector<int> target_offset_;  // first residual of each target
  std::vector<int> limited_joints_;  // joints with position limits, one hinge each per target
  std::vector<char> torque_row_;     // per path row: a torque row (else a clearance or load row)
};

}  // namespace modsynth::synth
