#include "modsynth/kinematics/chain_workspace.hpp"

namespace modsynth::kinematics {

ChainWorkspace::ChainWorkspace(const model::Chain& chain)
    : R(chain.numFrames(), Eigen::Matrix3d::Identity()),
      p(chain.numFrames(), Eigen::Vector3d::Zero()),
      q(Eigen::VectorXd::Zero(chain.numJoints())),
      d(Eigen::VectorXd::Zero(chain.numDesign())),
      Jq(6, chain.numJoints()),
      Jd(6, chain.numDesign()),
      tau(Eigen::VectorXd::Zero(chain.numJoints())),
      dtau_dq(Eigen::MatrixXd::Zero(chain.numJoints(), chain.numJoints())),
      dtau_dd(Eigen::MatrixXd::Zero(chain.numJoints(), chain.numDesign())),
      design_cos(chain.numDesign()),
      design_sin(chain.numDesign()),
      trig_d(chain.numDesign()),
      joint_cos(chain.numJoints()),
      joint_sin(chain.numJoints()),
      slot_mass(chain.variable_motions.size(), 0.0),
      slot_moment(chain.variable_motions.size(), Eigen::Vector3d::Zero()),
      joint_wz(Eigen::MatrixX3d::Zero(chain.numJoints(), 3)),
      joint_lever(Eigen::MatrixX3d::Zero(chain.numJoints(), 3)),
      joint_wzo(Eigen::VectorXd::Zero(chain.numJoints())) {
  Jq.setZero();
  Jd.setZero();
}

}  // namespace modsynth::kinematics
