#pragma once
// Per-thread mutable state for the kinematics of one Chain (pinocchio's Data): frames,
// Jacobians and torques, all preallocated so the inner loop allocates nothing.
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

struct ChainWorkspace {
  explicit ChainWorkspace(const model::Chain& chain);

  // Filled by forwardKinematics: frame f in world coordinates, f = 0 .. numFrames-1.
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> p;
  Eigen::VectorXd q;  ///< the joint angles of the last forwardKinematics call
  Eigen::VectorXd d;  ///< the design vector of the last call

  // Filled by toolJacobians: geometric Jacobian of the tool frame, rows 0-2 linear
  // velocity of the tool origin, rows 3-5 angular velocity, world frame.
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jq;  ///< 6 x numJoints
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jd;  ///< 6 x numDesign

  // Filled by gravityTorques: static joint torques that hold the arm against gravity
  // (pinocchio's generalized gravity), and their derivatives.
  Eigen::VectorXd tau;     ///< numJoints
  Eigen::MatrixXd dtau_dq; ///< numJoints x numJoints
  Eigen::MatrixXd dtau_dd; ///< numJoints x numDesign

  // cos and sin of every design variable, recomputed only when d changes: the waypoints
  // of one NLP evaluation share d, so their design rotations cost no trigonometry.
  Eigen::VectorXd design_cos, design_sin, trig_d;
  bool trig_valid = false;

  // Scratch for gravityTorques.
  std::vector<double> down_mass;           ///< mass on frames >= f
  std::vector<Eigen::Vector3d> down_moment;///< sum of mass * world COM on frames >= f
  std::vector<Eigen::Vector3d> body_com;   ///< world COM of each body
  std::vector<double> body_mass;
  std::vector<Eigen::Vector3d> joint_lever;///< (z_j x V_j) x W per joint, see statics.cpp
};

}  // namespace modsynth::kinematics
