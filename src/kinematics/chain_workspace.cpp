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
      down_mass(chain.numFrames() + 1, 0.0),
      down_moment(chain.numFrames() + 1, Eigen::Vector3d::Zero()),
      body_com(chain.bodies.size(), Eigen::Vector3d::Zero()),
      body_mass(chain.bodies.size(), 0.0),
      joint_lever(chain.numJoints(), Eigen::Vector3d::Zero()) {
  Jq.setZero();
  Jd.setZero();
}

}  // namespace modsynth::kinematics
