#include "modsynth/kinematics/statics.hpp"

#include <Eigen/Geometry>

namespace modsynth::kinematics {

using model::MotionType;

// With W = -gravity, the bodies downstream of joint j (frames > its motion mj) give
//   tau_j = (z_j x V_j) . W,   V_j = sum_b m_b (c_b - o_j) = S - M o_j,
// where S, M are the first moment and mass downstream. A variable v at motion k moves
// everything downstream of k by a screw (axis a_k through o_k), so
//   k > mj, rotation:    dtau_j = (z_j x (a_k x V_k)) . W   (only V_j changes)
//   k > mj, translation: dtau_j = (z_j x M_k a_k) . W
//   k <= mj, rotation:   dtau_j = (a_k x (z_j x V_j)) . W   (z_j and V_j turn together)
//   k <= mj, translation: 0
// plus, for a body whose mass depends on a design variable, its dm/dv term.
void gravityTorques(const model::Chain& chain, ChainWorkspace& ws, const Eigen::Vector3d& gravity,
                    bool with_gradient) {
  const Eigen::Vector3d W = -gravity;
  const int F = chain.numFrames();
  const int nb = static_cast<int>(chain.bodies.size());

  for (int f = 0; f <= F; ++f) {
    ws.down_mass[f] = 0.0;
    ws.down_moment[f].setZero();
  }
  for (int b = 0; b < nb; ++b) {
    const model::Body& body = chain.bodies[b];
    double m = body.mass;
    if (body.mass_variable >= 0) m += body.mass_slope * ws.d[body.mass_variable];
    ws.body_mass[b] = m;
    ws.body_com[b].noalias() = ws.p[body.frame] + ws.R[body.frame] * body.com;
    ws.down_mass[body.frame] += m;
    ws.down_moment[body.frame] += m * ws.body_com[b];
  }
  for (int f = F - 1; f >= 0; --f) {
    ws.down_mass[f] += ws.down_mass[f + 1];
    ws.down_moment[f] += ws.down_moment[f + 1];
  }

  ws.tau.setZero();
  for (const int k : chain.joint_motions) {
    const Eigen::Vector3d z = ws.R[k].col(2);
    const Eigen::Vector3d V = ws.down_moment[k + 1] - ws.down_mass[k + 1] * ws.p[k];
    const Eigen::Vector3d zxV = z.cross(V);
    const int j = chain.motions[k].variable;
    ws.tau[j] = zxV.dot(W);
    ws.joint_lever[j] = zxV.cross(W);
  }
  if (!with_gradient) return;

  ws.dtau_dq.setZero();
  ws.dtau_dd.setZero();
  for (const int k : chain.variable_motions) {
    const model::Motion& mk = chain.motions[k];
    const Eigen::Vector3d a = ws.R[k].col(mk.axis);
    Eigen::Vector3d u;  // d V_j / dv for every joint upstream of k
    if (mk.type == MotionType::DesignTranslation)
      u = ws.down_mass[k + 1] * a;
    else
      u = a.cross(ws.down_moment[k + 1] - ws.down_mass[k + 1] * ws.p[k]);
    const Eigen::Vector3d uxW = u.cross(W);
    auto column = (mk.type == MotionType::Joint) ? ws.dtau_dq.col(mk.variable) : ws.dtau_dd.col(mk.variable);
    const bool rotation = mk.type != MotionType::DesignTranslation;
    for (int j = 0; j < static_cast<int>(chain.joint_motions.size()); ++j) {
      const int mj = chain.joint_motions[j];
      if (mj < k)
        column[j] += ws.R[mj].col(2).dot(uxW);
      else if (rotation)
        column[j] += a.dot(ws.joint_lever[j]);
    }
  }
  for (const int b : chain.variable_bodies) {
    const model::Body& body = chain.bodies[b];
    for (int j = 0; j < static_cast<int>(chain.joint_motions.size()); ++j) {
      const int mj = chain.joint_motions[j];
      if (mj >= body.frame) break;  // joints are in chain order
      const Eigen::Vector3d z = ws.R[mj].col(2);
      ws.dtau_dd(j, body.mass_variable) += body.mass_slope * z.cross(ws.body_com[b] - ws.p[mj]).dot(W);
    }
  }
}

}  // namespace modsynth::kinematics
