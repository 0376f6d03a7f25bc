#pragma once
// Geometric Jacobians with respect to joint angles AND design variables (Whitman &
// Choset Eq. 9-12): a design variable is a joint that does not move between waypoints,
// so one column rule serves both. Call forwardKinematics first.
#include <Eigen/Core>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

/// Fills ws.Jq (6 x numJoints) and ws.Jd (6 x numDesign) for the tool frame.
void toolJacobians(const model::Chain& chain, ChainWorkspace& ws);

/// Position Jacobian of a world point `x` rigidly attached to frame `frame`.
/// \param[out] Jq  3 x numJoints;  \param[out] Jd  3 x numDesign (both overwritten)
void pointJacobian(const model::Chain& chain, const ChainWorkspace& ws, int frame, const Eigen::Vector3d& x,
                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jq,
                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jd);

/// Derivative of the tool z axis (the tip axis) from ws.Jq/ws.Jd (call toolJacobians).
/// \param[out] Aq  3 x numJoints;  \param[out] Ad  3 x numDesign
void tipAxisJacobian(const model::Chain& chain, const ChainWorkspace& ws,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Aq,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Ad);

}  // namespace modsynth::kinematics
