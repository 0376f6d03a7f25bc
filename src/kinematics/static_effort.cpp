#include "modsynth/kinematics/static_effort.hpp"

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/statics.hpp"

namespace modsynth::kinematics {

double staticEffort(const model::Chain& chain, const Eigen::VectorXd& d, const std::vector<double>& t,
                    const std::vector<Eigen::VectorXd>& q, const Eigen::Vector3d& gravity) {
  ChainWorkspace ws(chain);
  double sum = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < q.size() && k < t.size(); ++k) {
    forwardKinematics(chain, ws, q[k], d);
    gravityTorques(chain, ws, gravity, false);
    const double now = ws.tau.squaredNorm();
    if (k > 0) sum += 0.5 * (previous + now) * (t[k] - t[k - 1]);
    previous = now;
  }
  return sum;
}

}  // namespace modsynth::kinematics
