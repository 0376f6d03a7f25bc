#include "modsynth/kinematics/jacobians.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

namespace modsynth::kinematics {

using model::MotionType;

void toolJacobians(const model::Chain& chain, ChainWorkspace& ws) {
  ws.Jq.setZero();
  ws.Jd.setZero();
  const Eigen::Vector3d& x = ws.p[chain.toolFrame()];
  for (const int k : chain.variable_motions) {
    const model::Motion& m = chain.motions[k];
    const Eigen::Vector3d w = ws.R[k].col(m.axis);
    auto col = (m.type == MotionType::Joint) ? ws.Jq.col(m.variable) : ws.Jd.col(m.variable);
    if (m.type == MotionType::DesignTranslation) {
      col.head<3>() += w;
    } else {  // a rotation about w through the frame origin
      col.head<3>() += w.cross(x - ws.p[k]);
      col.tail<3>() += w;
    }
  }
}

void pointJacobian(const model::Chain& chain, const ChainWorkspace& ws, int frame, const Eigen::Vector3d& x,
                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jq,
                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jd) {
  if (frame < 0 || frame >= chain.numFrames()) throw std::invalid_argument("pointJacobian: frame out of range");
  if (Jq.cols() != chain.numJoints() || Jd.cols() != chain.numDesign())
    throw std::invalid_argument("pointJacobian: output sizes do not match the chain");
  Jq.setZero();
  Jd.setZero();
  for (int k = 0; k < frame; ++k) {
    const model::Motion& m = chain.motions[k];
    if (m.type == MotionType::Fixed) continue;
    const Eigen::Vector3d w = ws.R[k].col(m.axis);
    auto col = (m.type == MotionType::Joint) ? Jq.col(m.variable) : Jd.col(m.variable);
    if (m.type == MotionType::DesignTranslation)
      col += w;
    else
      col += w.cross(x - ws.p[k]);
  }
}

void tipAxisJacobian(const model::Chain& chain, const ChainWorkspace& ws,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Aq,
                     Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Ad) {
  if (Aq.cols() != chain.numJoints() || Ad.cols() != chain.numDesign())
    throw std::invalid_argument("tipAxisJacobian: output sizes do not match the chain");
  // dz/dv = omega_v x z for the tool z axis.
  const Eigen::Vector3d z = ws.R[chain.toolFrame()].col(2);
  for (int j = 0; j < chain.numJoints(); ++j) Aq.col(j) = ws.Jq.col(j).tail<3>().cross(z);
  for (int i = 0; i < chain.numDesign(); ++i) Ad.col(i) = ws.Jd.col(i).tail<3>().cross(z);
}

}  // namespace modsynth::kinematics
