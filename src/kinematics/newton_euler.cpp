#include "modsynth/kinematics/newton_euler.hpp"

#include <stdexcept>

namespace modsynth::kinematics {

// Forward: the angular velocity w_j and acceleration al_j of the link after joint j,
// and the linear acceleration of the point o_j (on both sides of joint j), with the
// base accelerating at -gravity so that gravity enters as an inertial force:
//   w_j  = w_{j-1} + z_j dq_j
//   al_j = al_{j-1} + z_j ddq_j + w_{j-1} x z_j dq_j
//   a(o_j) = a(o_{j-1}) + al_{j-1} x r + w_{j-1} x (w_{j-1} x r),  r = o_j - o_{j-1}.
// Backward: each body's force F = m a(c) and moment about its COM N = I al + w x I w;
// joint j holds everything after it: tau_j = z_j . sum_b ((c_b - o_j) x F_b + N_b).
Eigen::VectorXd newtonEuler(const std::vector<WorldJoint>& joints, const std::vector<WorldBody>& bodies,
                            const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, const Eigen::Vector3d& gravity) {
  const int n = static_cast<int>(joints.size());
  if (dq.size() != n || ddq.size() != n) throw std::invalid_argument("newtonEuler: size mismatch");
  // Index 0: the base (at rest, accelerating at -gravity at the world origin); j + 1: after joint j.
  std::vector<Eigen::Vector3d> w(n + 1, Eigen::Vector3d::Zero()), al(n + 1, Eigen::Vector3d::Zero()),
      a(n + 1, Eigen::Vector3d::Zero()), o(n + 1, Eigen::Vector3d::Zero());
  a[0] = -gravity;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d& z = joints[j].axis;
    const Eigen::Vector3d r = joints[j].origin - o[j];
    o[j + 1] = joints[j].origin;
    a[j + 1] = a[j] + al[j].cross(r) + w[j].cross(w[j].cross(r));
    w[j + 1] = w[j] + z * dq[j];
    al[j + 1] = al[j] + z * ddq[j] + w[j].cross(z) * dq[j];
  }
  // Per link, the force and the moment about o of its bodies, summed from the tip down.
  std::vector<Eigen::Vector3d> force(n + 1, Eigen::Vector3d::Zero()), moment(n + 1, Eigen::Vector3d::Zero());
  for (const auto& b : bodies) {
    if (b.mass <= 0.0 && b.inertia.isZero(0.0)) continue;
    const int k = b.joints_before;
    if (k < 0 || k > n) throw std::invalid_argument("newtonEuler: a body after a joint that is not there");
    const Eigen::Vector3d r = b.com - o[k];
    const Eigen::Vector3d ac = a[k] + al[k].cross(r) + w[k].cross(w[k].cross(r));
    const Eigen::Vector3d F = b.mass * ac;
    const Eigen::Vector3d N = b.inertia * al[k] + w[k].cross(b.inertia * w[k]);
    force[k] += F;
    moment[k] += r.cross(F) + N;  // about o_k
  }
  Eigen::VectorXd tau(n);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();  // about o_{j+1}
  for (int j = n - 1; j >= 0; --j) {
    // Move the sum from o_{j+2} to o_{j+1}, then add link j + 1's own.
    if (j + 2 <= n) M += (o[j + 2] - o[j + 1]).cross(F);
    F += force[j + 1];
    M += moment[j + 1];
    tau[j] = joints[j].axis.dot(M);
  }
  return tau;
}

}  // namespace modsynth::kinematics
