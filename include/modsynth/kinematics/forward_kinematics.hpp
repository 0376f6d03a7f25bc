#pragma once
#include <Eigen/Core>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

/// Computes every frame of `chain` in world coordinates into ws.R and ws.p.
/// \param q  joint angles, size chain.numJoints()
/// \param d  design vector, size chain.numDesign()
/// Throws std::invalid_argument on a size mismatch. Allocates nothing.
void forwardKinematics(const model::Chain& chain, ChainWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& d);

}  // namespace modsynth::kinematics
