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

// R = R * Rot(axis, angle), in place, by updating the two columns the rotation mixes.
template <int I, int J>
inline void mixColumns(Eigen::Matrix3d& R, double c, double s) {
  const Eigen::Vector3d ci = R.col(I), cj = R.col(J);
  R.col(I) = c * ci + s * cj;
  R.col(J) = c * cj - s * ci;
}

inline void rotateAbout(Eigen::Matrix3d& R, int axis, double c, double s) {
  switch (axis) {
    case 0: mixColumns<1, 2>(R, c, s); break;
    case 1: mixColumns<2, 0>(R, c, s); break;
    default: mixColumns<0, 1>(R, c, s); break;
  }
}

}  // namespace

void forwardKinematics(const model::Chain& chain, ChainWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& d) {
  checkSize("q", chain.numJoints(), q.size());
  checkSize("d", chain.numDesign(), d.size());
  checkSize("workspace", chain.numFrames(), static_cast<Eigen::Index>(ws.R.size()));
  ws.q = q;
  ws.d = d;
  if (!ws.trig_valid || ws.trig_d != d) {
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      ws.design_cos[i] = std::cos(d[i]);
      ws.design_sin[i] = std::sin(d[i]);
    }
    ws.trig_d = d;
    ws.trig_valid = true;
  }
  // The running frame lives in locals; each frame is only stored, never re-read.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  ws.R[0] = R;
  ws.p[0] = p;
  const int K = static_cast<int>(chain.motions.size());
  for (int k = 0; k < K; ++k) {
    const model::Motion& m = chain.motions[k];
    switch (m.type) {
      case model::MotionType::Fixed:
        p.noalias() += R * m.translation;
        if (m.rotates) R = (R * m.rotation).eval();
        break;
      case model::MotionType::Joint: {
        const double angle = q[m.variable];
        rotateAbout(R, m.axis, std::cos(angle), std::sin(angle));
        break;
      }
      case model::MotionType::DesignRotation:
        rotateAbout(R, m.axis, ws.design_cos[m.variable], ws.design_sin[m.variable]);
        break;
      case model::MotionType::DesignTranslation:
        p.noalias() += d[m.variable] * R.col(m.axis);
        break;
    }
    ws.R[k + 1] = R;
    ws.p[k + 1] = p;
  }
}

}  // namespace modsynth::kinematics
