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
  const int nv = static_cast<int>(chain.variable_motions.size());
  const int nj = chain.numJoints();
  const int nb = static_cast<int>(chain.bodies.size());

  // M_s and S_s per slot: each body goes to the last slot before it, then suffix sums.
  // A body before every variable motion (a fixed base) moves with nothing.
  for (int s = 0; s < nv; ++s) {
    ws.slot_mass[s] = 0.0;
    ws.slot_moment[s].setZero();
  }
  for (int b = 0; b < nb; ++b) {
    const int s = chain.body_slot[b];
    if (s < 0) continue;
    const model::Body& body = chain.bodies[b];
    double m = body.mass;
    if (body.mass_variable >= 0) m += body.mass_slope * ws.d[body.mass_variable];
    ws.slot_mass[s] += m;
    if (body.com.isZero(0.0))  // half of a link's tube: its mass sits at the frame origin
      ws.slot_moment[s].noalias() += m * ws.p[body.frame];
    else
      ws.slot_moment[s].noalias() += m * (ws.p[body.frame] + ws.R[body.frame] * body.com);
  }
  for (int s = nv - 2; s >= 0; --s) {
    ws.slot_mass[s] += ws.slot_mass[s + 1];
    ws.slot_moment[s] += ws.slot_moment[s + 1];
  }

  // tau_j = (z_j x V_j) . W = (W x z_j) . V_j
  for (int j = 0; j < nj; ++j) {
    const int k = chain.joint_motions[j];
    const int s = chain.joint_slot[j];
    const Eigen::Vector3d z = ws.R[k].col(2);
    const Eigen::Vector3d V = ws.slot_moment[s] - ws.slot_mass[s] * ws.p[k];
    const Eigen::Vector3d wz = W.cross(z);
    ws.joint_wz.row(j) = wz;
    ws.joint_wzo[j] = wz.dot(ws.p[k]);
    ws.tau[j] = wz.dot(V);
    ws.joint_lever.row(j) = z.cross(V).cross(W);
  }
  if (!with_gradient) return;

  // Column of variable v at slot s: the joints upstream of it (a prefix, joints are in
  // chain order) see V_j change by u; the joints from it on turn with it if it rotates.
  const double *wx = ws.joint_wz.col(0).data(), *wy = ws.joint_wz.col(1).data(), *wz = ws.joint_wz.col(2).data();
  const double *lx = ws.joint_lever.col(0).data(), *ly = ws.joint_lever.col(1).data(),
               *lz = ws.joint_lever.col(2).data();
  ws.dtau_dq.setZero();
  ws.dtau_dd.setZero();  // a design variable may drive more than one motion
  for (int s = 0; s < nv; ++s) {
    const int k = chain.variable_motions[s];
    const model::Motion& mk = chain.motions[k];
    const Eigen::Vector3d a = ws.R[k].col(mk.axis);
    const bool translation = mk.type == MotionType::DesignTranslation;
    const Eigen::Vector3d u = translation
                                  ? Eigen::Vector3d(ws.slot_mass[s] * a)
                                  : Eigen::Vector3d(a.cross(ws.slot_moment[s] - ws.slot_mass[s] * ws.p[k]));
    const int up = chain.joints_upstream[s];
    const bool joint = mk.type == MotionType::Joint;
    double* __restrict column = joint ? ws.dtau_dq.col(mk.variable).data() : ws.dtau_dd.col(mk.variable).data();
    for (int j = 0; j < up; ++j) column[j] += wx[j] * u.x() + wy[j] * u.y() + wz[j] * u.z();
    if (!translation)
      for (int j = up; j < nj; ++j) column[j] += lx[j] * a.x() + ly[j] * a.y() + lz[j] * a.z();
  }
  // (W x z_j) . (c_b - o_j) per kg of a body whose mass follows a design variable.
  for (const int b : chain.variable_bodies) {
    const model::Body& body = chain.bodies[b];
    const Eigen::Vector3d c = ws.p[body.frame] + ws.R[body.frame] * body.com;
    const int up = chain.body_joints[b];
    double* __restrict column = ws.dtau_dd.col(body.mass_variable).data();
    for (int j = 0; j < up; ++j)
      column[j] += body.mass_slope * (wx[j] * c.x() + wy[j] * c.y() + wz[j] * c.z() - ws.joint_wzo[j]);
  }
}

}  // namespace modsynth::kinematics
