#include "modsynth/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace modsynth::kinematics {
namespace {

void checkSize(const char* what, Eigen::Index expected, Eigen::Index actual) {
  if (expected != actual)
    throw std::invalid_argument(std::string("forwardKinematics: ") + what + " has size " +
                                std::to_string(actual) + ", expected " + std::to_string(expected));
}

// R_out = R_in * Rot(axis, angle), by updating the two columns the rotation mixes.
inline void rotateAbout(const Eigen::Matrix3d& R_in, int axis, double angle, Eigen::Matrix3d& R_out) {
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  const double c = std::cos(angle), s = std::sin(angle);
  R_out.col(axis) = R_in.col(axis);
  R_out.col(i) = c * R_in.col(i) + s * R_in.col(j);
  R_out.col(j) = c * R_in.col(j) - s * R_in.col(i);
}

}  // namespace

void forwardKinematics(const model::Chain& chain, ChainWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& d) {
  checkSize("q", chain.numJoints(), q.size());
  checkSize("d", chain.numDesign(), d.size());
  checkSize("workspace", chain.numFrames(), static_cast<Eigen::Index>(ws.R.size()));
  ws.q = q;
  ws.d = d;
  ws.R[0].setIdentity();
  ws.p[0].setZero();
  const int K = static_cast<int>(chain.motions.size());
  for (int k = 0; k < K; ++k) {
    const model::Motion& m = chain.motions[k];
    const Eigen::Matrix3d& R = ws.R[k];
    const Eigen::Vector3d& p = ws.p[k];
    switch (m.type) {
      case model::MotionType::Fixed:
        ws.R[k + 1].noalias() = R * m.rotation;
        ws.p[k + 1].noalias() = p + R * m.translation;
        break;
      case model::MotionType::Joint:
        rotateAbout(R, m.axis, q[m.variable], ws.R[k + 1]);
        ws.p[k + 1] = p;
        break;
      case model::MotionType::DesignRotation:
        rotateAbout(R, m.axis, d[m.variable], ws.R[k + 1]);
        ws.p[k + 1] = p;
        break;
      case model::MotionType::DesignTranslation:
        ws.R[k + 1] = R;
        ws.p[k + 1].noalias() = p + d[m.variable] * R.col(m.axis);
        break;
    }
  }
}

}  // namespace modsynth::kinematics
