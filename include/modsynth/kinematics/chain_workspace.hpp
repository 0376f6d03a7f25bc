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
  Eigen::VectorXd joint_cos, joint_sin;  ///< of q, for the frame loop

  // Scratch for gravityTorques, per slot (variable motion) and per joint.
  std::vector<double> slot_mass;            ///< mass carried by slot s (frames after it)
  std::vector<Eigen::Vector3d> slot_moment; ///< sum of mass * world COM carried by slot s
  // Row j, one column per coordinate, so the gradient's loops over joints vectorize.
  Eigen::Matrix<double, Eigen::Dynamic, 3> joint_wz;    ///< W x z_j, W = -gravity
  Eigen::Matrix<double, Eigen::Dynamic, 3> joint_lever; ///< (z_j x V_j) x W, see statics.cpp
  Eigen::VectorXd joint_wzo;                            ///< (W x z_j) . o_j
};

}  // namespace modsynth::kinematics
