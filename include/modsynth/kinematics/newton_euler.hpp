#pragma once
// Inverse dynamics of a serial arm of revolute joints (the recursive Newton-Euler
// algorithm, in world coordinates): the joint torques that move every body with joint
// velocities dq and accelerations ddq against gravity. It reads only poses, axes and
// inertials, so the chain (kinematics/chain_dynamics.hpp) and the URDF check
// (verify/design_check.hpp) feed it from their own kinematics.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace modsynth::kinematics {

/// Joint j's axis in the world: a unit vector through `origin`.
struct WorldJoint {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

/// A rigid body at its world pose, carried by the first `joints_before` joints.
struct WorldBody {
  int joints_before = 0;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< world
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, world axes
};

/// tau = M(q) ddq + C(q, dq) dq + g(q), the same as pinocchio's rnea. The base is fixed;
/// gravity in m/s^2, world frame.
Eigen::VectorXd newtonEuler(const std::vector<WorldJoint>& joints, const std::vector<WorldBody>& bodies,
                            const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, const Eigen::Vector3d& gravity);

}  // namespace modsynth::kinematics
