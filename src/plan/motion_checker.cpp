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
  const auto& chain = model.chain();
  const auto& segs = chain.segments;
  const int n = chain.numJoints(), S = static_cast<int>(segs.size());
  const auto& kin = ws_->kin;
  kinematics::forwardKinematics(chain, ws_->kin, Eigen::VectorXd::Zero(n), d_);
  // Segment lengths and the joints' axes depend on the design alone (fixed here).
  std::vector<double> length(S);
  double total = 0.0;
  for (int s = 0; s < S; ++s) total += length[s] = (kin.p[segs[s].to] - kin.p[segs[s].from]).norm();
  const double tol = 1e-9 * (1.0 + total);
  auto motion = [&](int j) { return chain.joint_motions[j]; };
  auto onAxis = [&](const Eigen::Vector3d& x, int j) {
    const int m = motion(j);
    const Eigen::Vector3d a = kin.R[m].col(chain.motions[m].axis), v = x - kin.p[m];
    return (v - v.dot(a) * a).norm() <= tol;
  };
  auto segmentOnAxis = [&](int s, int j) { return onAxis(kin.p[segs[s].from], j) && onAxis(kin.p[segs[s].to], j); };
  auto moves = [&](int j, int s) { return motion(j) < segs[s].to; };
  // L_j to the far end of segment s: the centre line is contiguous and a joint only
  // turns, so it starts at joint j's origin with the first segment j moves.
  auto lever = [&](int j, int s) {
    double L = 0.0;
    for (int k = 0; k <= s; ++k)
      if (segs[k].to > motion(j)) L += length[k];
    return L;
  };
  bool contiguous = true;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < S; ++k)
      if (moves(j, k)) {
        contiguous = contiguous && (kin.p[segs[k].from] - kin.p[motion(j)]).norm() <= tol;
        break;
      }
  auto lastJointBefore = [&](int frame) {
    int last = -1;
    for (int j = 0; j < n; ++j)
      if (motion(j) < frame) last = j;
    return last;
  };
  auto firstJointFrom = [&](int frame) {
    for (int j = 0; j < n; ++j)
      if (motion(j) >= frame) return j;
    return -1;
  };
  segment_lever_ = Eigen::MatrixXd::Zero(S, n);
  const int R = model.numPathRows(true);
  row_lever_ = Eigen::MatrixXd::Zero(R, n);
  if (!contiguous || chain.body_capsules) {
    // Segments that need not join up (a module set's body capsules): a frame f that
    // joint j moves is no farther from j's origin than the hops from joint origin to
    // joint origin up to the last joint k before f, then to f (a triangle inequality;
    // each hop joins two points of one rigid body, so its length is the same at every
    // q). A segment's points are no farther than its farther end; a pair's distance
    // changes at most as fast as both of its segments move.
    std::vector<double> hops(n, 0.0);  // from joint 0's origin to joint j's
    for (int j = 1; j < n; ++j) hops[j] = hops[j - 1] + (kin.p[motion(j)] - kin.p[motion(j - 1)]).norm();
    auto frameLever = [&](int j, int f) {
      const int k = lastJointBefore(f);
      return motion(j) < f ? hops[k] - hops[j] + (kin.p[f] - kin.p[motion(k)]).norm() : 0.0;
    };
    for (int s = 0; s < S; ++s)
      for (int j = 0; j < n; ++j)
        segment_lever_(s, j) = std::max(frameLever(j, segs[s].from), frameLever(j, segs[s].to));
    for (int r = 0; r < R; ++r) {
      const auto [a, b] = model.pathRowSegments(r);
      if (a < 0) continue;
      row_lever_.row(r) = segment_lever_.row(a);
      if (b >= 0) row_lever_.row(r) += segment_lever_.row(b);
    }
    return;
  }
  // A segment against the world: every joint before its end, except the last one when
  // the segment lies on that joint's axis (turning about it leaves the segment in place).
  for (int s = 0; s < S; ++s)
    for (int j = 0; j < n; ++j)
      if (moves(j, s) && !(j == lastJointBefore(segs[s].to) && segmentOnAxis(s, j))) segment_lever_(s, j) = lever(j, s);
  for (int r = 0; r < R; ++r) {
    const auto [a, b] = model.pathRowSegments(r);
    if (a < 0) continue;  // a torque row: checked at torque_step
    if (b < 0) {
      row_lever_.row(r) = segment_lever_.row(a);
      continue;
    }
    // Two parts of the arm (a before b): only their relative pose matters.
    for (int j = 0; j < n; ++j) {
      const int m = motion(j);
      if (!moves(j, b) || m < segs[a].from) continue;  // moves neither, or both as one body
      if (m < segs[a].to) {  // inside segment a: one body when a starts on the axis
        if (!onAxis(kin.p[segs[a].from], j)) row_lever_(r, j) = lever(j, a) + lever(j, b);
        continue;
      }
      const bool carries_a = j == firstJointFrom(segs[a].to) && segmentOnAxis(a, j);
      const bool carries_b = j == lastJointBefore(segs[b].to) && segmentOnAxis(b, j);
      if (!carries_a && !carries_b) row_lever_(r, j) = lever(j, b);
    }
  }
}

double MotionChecker::slack(const Eigen::VectorXd& q, bool with_fcl) const {
  return slackAndStep(q, with_fcl, nullptr, nullptr, nullptr, nullptr);
}

double MotionChecker::slackAndStep(const Eigen::VectorXd& q, bool with_fcl, const Eigen::VectorXd* row_rate,
                                   const Eigen::VectorXd* segment_rate, double* step, Advance* advance) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A row is measured again once half of its interval is used: a row about to run out
  // would otherwise force a step of what is left of it.
  if (advance)
    for (std::size_t r = 0; r < advance->holds_until.size(); ++r)
      advance->measure[r] = advance->holds_until[r] - advance->t <= advance->half[r];
  model_.evaluate(*ws_, q, d_, nullptr, constraints::RowGradients::none(), true, advance ? &advance->measure : nullptr);
  const auto& rows = ws_->rows;
  double s = kInf, t = kInf;
  for (int r = 0; r < rows.count; ++r) {
    const double below = rows.value[r] - rows.lower[r], above = rows.upper[r] - rows.value[r];
    const constraints::RowKind kind = model_.rowKind(nullptr, r);
    if (kind == constraints::RowKind::Torque || kind == constraints::RowKind::CarriedMass) {  // not metres
      if (below < 0.0 || above < 0.0) return -kInf;
      continue;
    }
    if (advance && !advance->measure[r]) {  // not measured: it holds until then
      t = std::min(t, advance->holds_until[r] - advance->t);
      continue;
    }
    s = std::min(s, below);
    const double rate = row_rate ? (*row_rate)[r] : 0.0;
    if (rate > 0.0) t = std::min(t, below / rate);
    if (advance) {
      advance->holds_until[r] = rate > 0.0 ? advance->t + below / rate : kInf;
      advance->half[r] = rate > 0.0 ? 0.5 * below / rate : 0.0;  // no joint of the motion moves it
    }
  }
  const geometry::CollisionWorld& world = model_.scene().world();
  if (with_fcl && !world.empty()) {
    // FCL on the arm's capsules (meshes exactly, where the rows use their bounding box).
    // Parts no joint moves relative to the world (the base, and a capsule that turns in
    // place on the first joint's axis) are the same along a path: their rows hold for
    // the design.
    const auto& chain = model_.chain();
    const auto& kin = ws_->kin;
    for (int k = 0; k < static_cast<int>(chain.segments.size()); ++k) {
      const double radius = chain.capsuleRadius(k, model_.task().clearance);
      const auto& seg = chain.segments[k];
      if (chain.fixedToMount(k)) continue;
      const Eigen::Vector3d a = kin.p[seg.from], b = kin.p[seg.to];
      const double length = (b - a).norm();
      if (length < 1e-9) continue;
      const double d = world.capsuleDistance(geometry::segmentFrame(a, b), radius, length);
      s = std::min(s, d);
      if (segment_rate && (*segment_rate)[k] > 0.0) t = std::min(t, d / (*segment_rate)[k]);
    }
  }
  if (step) *step = t;
  return s;
}

bool MotionChecker::motionValid(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, MotionStats* stats,
                                bool with_fcl) const {
  const Eigen::VectorXd dq = qb - qa, adq = dq.cwiseAbs();
  // How fast each row (and each segment against the world) can change per unit of t.
  const Eigen::VectorXd row_rate = row_lever_ * adq, segment_rate = segment_lever_ * adq;
  const double torque_dt = adq.maxCoeff() > 0.0 ? torque_step_ / adq.maxCoeff() : 1.0;
  constexpr double kMinStep = 1e-6;  // a motion grazing an obstacle this closely is refused
  double t = 0.0;
  long checked = 0;
  bool ok = true;
  // A clearance row measured at t holds up to t + slack / rate: only the rows whose
  // interval has run out are measured again (a row far from its bound rarely is).
  advance_.t = 0.0;
  advance_.holds_until.assign(static_cast<std::size_t>(model_.numPathRows()), -1.0);
  advance_.half.assign(advance_.holds_until.size(), 0.0);
  advance_.measure.assign(advance_.holds_until.size(), 1);
  while (true) {
    double step = 0.0;
    advance_.t = t;
    const double s = slackAndStep(qa + t * dq, with_fcl, &row_rate, &segment_rate, &step, &advance_);
    ++checked;
    if (s < 0.0) {
      ok = false;
      break;
    }
    if (t >= 1.0) break;
    step = std::min(step, torque_dt);
    if (step < kMinStep) {
      ok = false;
      break;
    }
    t = std::min(1.0, t + step);
  }
  if (stats) stats->states_checked += checked;
  return ok;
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
