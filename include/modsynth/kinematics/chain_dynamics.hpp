#pragma once
// The inverse dynamics of one design (a chain at design d, with the task's payload):
// joint torques for (q, dq, ddq), from the link inertials the URDF writes, plus each
// actuator's rotor inertia (where its catalog gives one) times its joint acceleration.
#include <vector>

#include <Eigen/Core>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/kinematics/link_inertia.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

class ChainDynamics {
 public:
  /// `chain` must outlive this object. Not thread-safe (one workspace).
  ChainDynamics(const model::Chain& chain, Eigen::VectorXd d, const Eigen::Vector3d& gravity);
  int numJoints() const { return chain_.numJoints(); }
  /// N m per joint.
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) const;

 private:
  const model::Chain& chain_;
  Eigen::VectorXd d_;
  Eigen::Vector3d gravity_;
  std::vector<LinkInertial> links_;
  mutable ChainWorkspace ws_;
};

/// Romiti et al.'s effort of a timed motion: the integral of tau^T tau dt with tau the
/// inverse-dynamics torques at each row (velocities and accelerations included), by the
/// trapezoid rule over the rows (N^2 m^2 s).
double motionEffort(const ChainDynamics& dynamics, const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                    const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd);

}  // namespace modsynth::kinematics
