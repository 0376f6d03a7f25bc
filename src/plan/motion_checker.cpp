#include "modsynth/plan/motion_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"

namespace modsynth::plan {

MotionChecker::MotionChecker(const constraints::WaypointModel& model, Eigen::VectorXd design, double torque_step)
    : model_(model),
      d_(std::move(design)),
      torque_step_(torque_step),
      ws_(std::make_unique<constraints::WaypointWorkspace>(model)) {
  // R_j: the centre line beyond joint j is no longer than its segments' lengths.
  const auto& chain = model.chain();
  kinematics::forwardKinematics(chain, ws_->kin, Eigen::VectorXd::Zero(chain.numJoints()), d_);
  reach_ = Eigen::VectorXd::Zero(chain.numJoints());
  for (const auto& seg : chain.segments) {
    const double length = (ws_->kin.p[seg.to] - ws_->kin.p[seg.from]).norm();
    for (int j = 0; j < chain.numJoints(); ++j)
      if (chain.joint_motions[j] < seg.to) reach_[j] += length;
  }
}

double MotionChecker::slack(const Eigen::VectorXd& q, bool with_fcl) const {
  model_.evaluate(*ws_, q, d_, nullptr, false, true);
  const auto& rows = ws_->rows;
  double s = std::numeric_limits<double>::infinity();
  for (int r = 0; r < rows.count; ++r) {
    const double below = rows.value[r] - rows.lower[r], above = rows.upper[r] - rows.value[r];
    if (model_.rowKind(nullptr, r) == constraints::RowKind::Torque) {
      if (below < 0.0 || above < 0.0) return -std::numeric_limits<double>::infinity();
      continue;
    }
    s = std::min(s, below);
  }
  const geometry::CollisionWorld& world = model_.scene().world();
  if (!with_fcl || world.empty()) return s;
  // FCL on the arm's capsules (meshes exactly, where the rows use their bounding box).
  // Parts fixed to the base do not move along a path: their rows hold for the design.
  const auto& chain = model_.chain();
  const auto& kin = ws_->kin;
  const double radius = model_.task().clearance;
  const int first_joint = chain.joint_motions.empty() ? chain.numFrames() : chain.joint_motions.front();
  for (const auto& seg : chain.segments) {
    if (seg.to <= first_joint) continue;
    const Eigen::Vector3d a = kin.p[seg.from], b = kin.p[seg.to];
    const double length = (b - a).norm();
    if (length < 1e-9) continue;
    s = std::min(s, world.capsuleDistance(geometry::segmentFrame(a, b), radius, length));
  }
  return s;
}

bool MotionChecker::motionValid(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, MotionStats* stats,
                                bool with_fcl) const {
  const Eigen::VectorXd dq = qb - qa;
  // Largest displacement of any point of the arm per unit of the motion parameter t.
  const double sweep = dq.cwiseAbs().dot(reach_);
  const double torque_dt = dq.cwiseAbs().maxCoeff() > 0.0 ? torque_step_ / dq.cwiseAbs().maxCoeff() : 1.0;
  constexpr double kMinStep = 1e-6;  // a motion grazing an obstacle this closely is refused
  double t = 0.0;
  long checked = 0;
  while (true) {
    const double s = slack(qa + t * dq, with_fcl);
    ++checked;
    if (s < 0.0) {
      if (stats) stats->states_checked += checked;
      return false;
    }
    if (t >= 1.0) break;
    // Self-collision pairs move relative to each other by up to twice the sweep.
    double step = sweep > 0.0 ? s / (2.0 * sweep) : 1.0;
    step = std::min(step, torque_dt);
    if (step < kMinStep) {
      if (stats) stats->states_checked += checked;
      return false;
    }
    t = std::min(1.0, t + step);
  }
  if (stats) stats->states_checked += checked;
  return true;
}

double MotionChecker::toolPathLength(const std::vector<Eigen::VectorXd>& path, int samples) const {
  const auto& chain = model_.chain();
  auto& kin = ws_->kin;
  double length = 0.0;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    for (int s = i == 0 ? 0 : 1; s <= samples; ++s) {
      kinematics::forwardKinematics(chain, kin, path[i] + (double(s) / samples) * (path[i + 1] - path[i]), d_);
      const Eigen::Vector3d p = kin.p[chain.toolFrame()];
      if (i > 0 || s > 0) length += (p - last).norm();
      last = p;
    }
  return length;
}

}  // namespace modsynth::plan
