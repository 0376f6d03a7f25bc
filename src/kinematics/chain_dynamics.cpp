#include "modsynth/kinematics/chain_dynamics.hpp"

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/newton_euler.hpp"

namespace modsynth::kinematics {

ChainDynamics::ChainDynamics(const model::Chain& chain, Eigen::VectorXd d, const Eigen::Vector3d& gravity)
    : chain_(chain), d_(std::move(d)), gravity_(gravity), links_(linkInertials(chain, d_, true)), ws_(chain) {}

Eigen::VectorXd ChainDynamics::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                       const Eigen::VectorXd& ddq) const {
  forwardKinematics(chain_, ws_, q, d_);
  const int n = chain_.numJoints();
  std::vector<WorldJoint> joints(n);
  std::vector<WorldBody> bodies;
  bodies.reserve(n + 1);
  for (int l = 0; l <= n; ++l) {
    // Link l's frame turns with joint l - 1: the frame after that joint's rotation.
    const int f = l == 0 ? 0 : chain_.joint_motions[l - 1] + 1;
    const Eigen::Matrix3d& R = ws_.R[f];
    if (l > 0) joints[l - 1] = {ws_.p[f], R.col(2)};
    const LinkInertial& in = links_[l];
    bodies.push_back({l, in.mass, ws_.p[f] + R * in.com, R * in.inertia * R.transpose()});
  }
  Eigen::VectorXd tau = newtonEuler(joints, bodies, dq, ddq, gravity_);
  for (int j = 0; j < n; ++j) tau[j] += chain_.joints[j].rotor_inertia * ddq[j];
  return tau;
}

double motionEffort(const ChainDynamics& dynamics, const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                    const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd) {
  double sum = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < q.size() && k < t.size(); ++k) {
    const double now = dynamics.torques(q[k], qd[k], qdd[k]).squaredNorm();
    if (k > 0) sum += 0.5 * (previous + now) * (t[k] - t[k - 1]);
    previous = now;
  }
  return sum;
}

}  // namespace modsynth::kinematics
