#include "modsynth/kinematics/link_inertia.hpp"

#include <algorithm>

#include <Eigen/Geometry>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"

namespace modsynth::kinematics {

void MassSum::add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I) {
  if (m <= 0.0) return;
  mass_ += m;
  moment_ += m * c;
  parts_.push_back({m, c, I});
}

LinkInertial MassSum::total() const {
  LinkInertial out;
  if (mass_ <= 0.0) return out;
  out.mass = mass_;
  out.com = moment_ / mass_;
  for (const auto& p : parts_) {
    const Eigen::Vector3d r = p.c - out.com;
    out.inertia += p.I + p.m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return out;
}

Eigen::Matrix3d cylinderInertia(double m, double L, double r) {
  const double t = m * (3.0 * r * r + L * L) / 12.0;
  return Eigen::Vector3d(t, t, 0.5 * m * r * r).asDiagonal();
}

int linkOfFrame(const model::Chain& chain, int frame) {
  int link = 0;
  for (int j = 0; j < chain.numJoints(); ++j)
    if (chain.joint_motions[j] < frame) link = j + 1;
  return link;
}

std::vector<LinkInertial> linkInertials(const model::Chain& chain, const Eigen::VectorXd& d, bool with_payload) {
  // At q = 0 the frame before a joint and after it coincide: link j + 1's frame is the
  // chain frame at joint j's motion.
  ChainWorkspace ws(chain);
  forwardKinematics(chain, ws, Eigen::VectorXd::Zero(chain.numJoints()), d);
  const int n = chain.numJoints();
  std::vector<Eigen::Isometry3d> to_link(n + 1, Eigen::Isometry3d::Identity());
  for (int j = 0; j < n; ++j) {
    const int f = chain.joint_motions[j];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = ws.R[f];
    T.translation() = ws.p[f];
    to_link[j + 1] = T.inverse();
  }
  std::vector<MassSum> sums(n + 1);
  // A body that fills a tube adds its mass to the tube, which enters as one solid.
  std::vector<double> tube_mass(chain.shapes.size(), 0.0);
  for (const auto& body : chain.bodies) {
    if (body.is_payload && !with_payload) continue;
    const double m = body.mass + (body.mass_variable >= 0 ? body.mass_slope * d[body.mass_variable] : 0.0);
    if (body.shape >= 0) {
      tube_mass[body.shape] += m;
      continue;
    }
    const int b = linkOfFrame(chain, body.frame);
    const Eigen::Matrix3d R = to_link[b].linear() * ws.R[body.frame];
    sums[b].add(m, to_link[b] * (ws.p[body.frame] + ws.R[body.frame] * body.com), R * body.inertia * R.transpose());
  }
  for (std::size_t i = 0; i < chain.shapes.size(); ++i) {
    const model::Shape& sh = chain.shapes[i];
    if (tube_mass[i] <= 0.0) continue;
    const int b = linkOfFrame(chain, std::max(sh.frame, sh.to));
    const Eigen::Vector3d a = ws.p[sh.frame], c = ws.p[sh.to];
    // The tube's axis from a to c (any frame with that z axis: the cylinder is symmetric).
    const Eigen::Vector3d z = (c - a).norm() > 1e-12 ? Eigen::Vector3d((c - a).normalized()) : Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d Rt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
    const Eigen::Matrix3d R = to_link[b].linear() * Rt;
    sums[b].add(tube_mass[i], to_link[b] * (0.5 * (a + c)),
                R * cylinderInertia(tube_mass[i], (c - a).norm(), sh.radius) * R.transpose());
  }
  std::vector<LinkInertial> out;
  for (const auto& s : sums) out.push_back(s.total());
  return out;
}

}  // namespace modsynth::kinematics
