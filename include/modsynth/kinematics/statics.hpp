#pragma once
#include <Eigen/Core>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

/// Static joint torques that hold the chain still against `gravity` (m/s^2, world
/// frame): tau = dV/dq with V the potential energy, the same as pinocchio's
/// computeGeneralizedGravity. With `with_gradient`, also ws.dtau_dq and ws.dtau_dd.
/// Uses the frames of the last forwardKinematics call. Allocates nothing.
void gravityTorques(const model::Chain& chain, ChainWorkspace& ws, const Eigen::Vector3d& gravity,
                    bool with_gradient = true);

}  // namespace modsynth::kinematics
