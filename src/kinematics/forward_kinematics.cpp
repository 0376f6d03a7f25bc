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

// The running frame as four named columns, each rotation or translation about an axis
// known at compile time (the switches below), so the compiler can keep them in
// registers: indexing a 3 x 3 matrix by a runtime axis kept the frame in memory.
using Column = Eigen::Vector3d;
struct Frame {
  Column x, y, z, p;
};

// R = R * Rot(a, angle): the two columns other than a mix.
inline void mix(Column& ci, Column& cj, double c, double s) {
  const Column i = ci, j = cj;
  ci = c * i + s * j;
  cj = c * j - s * i;
}

inline void rotateAbout(Frame& f, int axis, double c, double s) {
  switch (axis) {
    case 0: mix(f.y, f.z, c, s); break;
    case 1: mix(f.z, f.x, c, s); break;
    default: mix(f.x, f.y, c, s); break;
  }
}

inline void translateAlong(Frame& f, int axis, double t) {
  switch (axis) {
    case 0: f.p += t * f.x; break;
    case 1: f.p += t * f.y; break;
    default: f.p += t * f.z; break;
  }
}

// p += R t and R = R M, column by column in the order of Eigen's 3 x 3 products.
inline void applyFixed(Frame& f, const model::Motion& m) {
  const Eigen::Vector3d& t = m.translation;
  f.p += f.x * t.x() + f.y * t.y() + f.z * t.z();
  if (!m.rotates) return;
  const Eigen::Matrix3d& M = m.rotation;
  const Column x = f.x * M(0, 0) + f.y * M(1, 0) + f.z * M(2, 0);
  const Column y = f.x * M(0, 1) + f.y * M(1, 1) + f.z * M(2, 1);
  f.z = f.x * M(0, 2) + f.y * M(1, 2) + f.z * M(2, 2);
  f.x = x;
  f.y = y;
}

inline void store(const Frame& f, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  R.col(0) = f.x;
  R.col(1) = f.y;
  R.col(2) = f.z;
  p = f.p;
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
    for (Eigen::Index i = 0; i < d.size(); ++i) sincos(d[i], &ws.design_sin[i], &ws.design_cos[i]);
    ws.trig_d = d;
    ws.trig_valid = true;
  }
  // All trigonometry before the loop: a call inside it would spill the frame's registers.
  // glibc's sincos reduces the angle once for both, with the same bits as sin and cos.
  for (Eigen::Index j = 0; j < q.size(); ++j) sincos(q[j], &ws.joint_sin[j], &ws.joint_cos[j]);
  Frame f{Column::UnitX(), Column::UnitY(), Column::UnitZ(), Column::Zero()};
  store(f, ws.R[0], ws.p[0]);
  const int K = static_cast<int>(chain.motions.size());
  for (int k = 0; k < K; ++k) {
    const model::Motion& m = chain.motions[k];
    switch (m.type) {
      case model::MotionType::Fixed:
        applyFixed(f, m);
        break;
      case model::MotionType::Joint:
        rotateAbout(f, m.axis, ws.joint_cos[m.variable], ws.joint_sin[m.variable]);
        break;
      case model::MotionType::DesignRotation:
        rotateAbout(f, m.axis, ws.design_cos[m.variable], ws.design_sin[m.variable]);
        break;
      case model::MotionType::DesignTranslation:
        translateAlong(f, m.axis, d[m.variable]);
        break;
    }
    store(f, ws.R[k + 1], ws.p[k + 1]);
  }
}

}  // namespace modsynth::kinematics
