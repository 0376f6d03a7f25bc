#include "modsynth/constraints/waypoint_model.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "modsynth/geometry/distance.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/jacobians.hpp"
#include "modsynth/kinematics/statics.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/model/carried_mass.hpp"

namespace modsynth::constraints {

using model::MotionType;
constexpr double kInf = 1e20;  // Ipopt reads |bound| >= 1e19 as no bound
constexpr double kDeg = math::kDegToRad;
constexpr double kBallSmoothing = 0.2;  // the ball row's delta, per radius

namespace {
// row = w^T J (or +=) for a 3 x n J, one coefficient at a time: a product expression of
// dynamic size would allocate a temporary on every call.
template <class Row, class Jacobian>
inline void setTimes(Row&& row, const Eigen::Vector3d& w, const Jacobian& J) {
  for (Eigen::Index c = 0; c < J.cols(); ++c) row[c] = w.dot(J.col(c));
}
template <class Row, class Jacobian>
inline void addTimes(Row&& row, const Eigen::Vector3d& w, const Jacobian& J) {
  for (Eigen::Index c = 0; c < J.cols(); ++c) row[c] += w.dot(J.col(c));
}

// What a self-collision row between segments a and b keeps: each capsule's radius and
// margin (2 (clearance + margin) when both are the clearance).
double selfClearance(const model::Chain& chain, int a, int b, double clearance, double margin) {
  return 2.0 * (0.5 * (chain.capsuleRadius(a, clearance) + chain.capsuleRadius(b, clearance)) + margin);
}
}  // namespace

namespace {
// At namespace scope, set up once before main: a function-local static would test its
// guard on every call, seven times per target in the row loop.
const Eigen::Vector3d kPositionDirections[kPositionSlabs] = {
    Eigen::Vector3d::UnitX(),
    Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ(),
    Eigen::Vector3d(1, 1, 1).normalized(),
    Eigen::Vector3d(1, 1, -1).normalized(),
    Eigen::Vector3d(1, -1, 1).normalized(),
    Eigen::Vector3d(1, -1, -1).normalized()};
}  // namespace

const Eigen::Vector3d& positionDirection(int k) { return kPositionDirections[k]; }

WaypointModel::WaypointModel(const model::Chain& chain, const task::TaskSpec& task, const scene::Scene& scene,
                             Margins margins)
    : chain_(chain), task_(task), scene_(scene), margins_(margins) {
  const auto& obstacles = scene.shapes();
  const int first_var = chain.variable_motions.empty() ? chain.numFrames() : chain.variable_motions.front();
  auto movesWithVariables = [&](int frame) { return frame > first_var; };
  frame_slot_.assign(chain.numFrames(), -1);
  auto slot = [&](int frame) {
    if (frame_slot_[frame] < 0) {
      frame_slot_[frame] = static_cast<int>(endpoint_frames_.size());
      endpoint_frames_.push_back(frame);
    }
    return frame_slot_[frame];
  };
  const int S = static_cast<int>(chain.segments.size());
  std::vector<int> seg_slot(S, -1);
  for (int s = 0; s < S; ++s) {
    const auto& seg = chain.segments[s];
    if (!movesWithVariables(seg.to)) {
      constant_segments_.push_back(s);
      continue;
    }
    seg_slot[s] = static_cast<int>(moving_segments_.size());
    moving_segments_.push_back({slot(seg.from), slot(seg.to)});
    moving_segment_index_.push_back(s);
  }
  for (int j = 0; j < chain.numJoints(); ++j)
    if (chain.joints[j].continuous_torque > 0.0) torque_joints_.push_back(j);
  // How many joints move frame `to` relative to frame `from` (from < to).
  auto jointsBetween = [&](int from, int to) {
    int n = 0;
    for (const int k : chain.joint_motions) n += k >= from && k < to;
    return n;
  };
  std::vector<GeometryRow> moving, design_only;
  for (int s = 0; s < S; ++s) {
    if (seg_slot[s] < 0) continue;
    for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
      // A part resting on its mounting surface touches it exactly: no margin there.
      const double required = requiredClearance(s, o);
      (jointsBetween(0, chain.segments[s].to) > 0 ? moving : design_only)
          .push_back({RowKind::Obstacle, seg_slot[s], o, required > 0.0 ? required + margins_.clearance : 0.0});
    }
  }
  // Self-collision (Campos Eq. 3): segments h, h' >= h + 2, unless everything between
  // them is fixed and either shorter than the row's bound 2 (clearance + margin), so the
  // row could never hold, or one of them is a fixed part and the other is bolted to it
  // (adjacent modules: an actuator's housing and its link tube). Such neighbours touch
  // by construction, whatever the clearance.
  auto designLength = [&](int s) { return chain.motions[chain.segments[s].to - 1].type == MotionType::DesignTranslation; };
  auto fixedLength = [&](int s) { return chain.motions[chain.segments[s].to - 1].translation.norm(); };
  for (int h = 0; h < S; ++h) {
    for (int h2 = h + (chain.body_capsules ? 1 : 2); h2 < S; ++h2) {
      if (seg_slot[h] < 0 && seg_slot[h2] < 0) continue;  // both fixed to the world
      if (chain.body_capsules) {
        // A module set's body capsules (Timor's rule): bodies of two modules with two
        // joints or more between. Bodies of one module are kept apart by its design (a
        // capsule's round ends would make a PowerBall's two flanges, 5 mm apart at the
        // closest, touch).
        if (jointsBetween(chain.segments[h].to, chain.segments[h2].from) < 2 ||
            chain.segments[h].module == chain.segments[h2].module)
          continue;
        moving.push_back({RowKind::SelfCollision, h, h2});
        slot(chain.segments[h].from), slot(chain.segments[h].to), slot(chain.segments[h2].from), slot(chain.segments[h2].to);
        continue;
      }
      bool variable_between = false;
      double fixed_between = 0.0;
      for (int k = h + 1; k < h2; ++k) {
        if (designLength(k)) variable_between = true;
        else fixed_between += fixedLength(k);
      }
      const bool bolted = (!designLength(h) || !designLength(h2)) &&
                          std::abs(chain.segments[h2].module - chain.segments[h].module) <= 1;
      const double apart = selfClearance(chain, h, h2, task.clearance, margins_.clearance);
      if (!variable_between && (fixed_between < apart || bolted)) continue;
      const bool rigid = jointsBetween(chain.segments[h].from, chain.segments[h2].to) == 0;
      (rigid ? design_only : moving).push_back({RowKind::SelfCollision, h, h2});
      slot(chain.segments[h].from), slot(chain.segments[h].to);  // self rows may name world-fixed ends
      slot(chain.segments[h2].from), slot(chain.segments[h2].to);
    }
  }
  geometry_rows_ = moving;
  geometry_rows_.insert(geometry_rows_.end(), design_only.begin(), design_only.end());
  design_only_geometry_ = static_cast<int>(design_only.size());
  for (const auto& l : chain.carried_limits) load_rows_.push_back({l, model::carriedMassGradient(chain, l.module)});
  design_only_rows_ = design_only_geometry_ + static_cast<int>(load_rows_.size());
  for (std::size_t i = 0; i < torque_joints_.size(); ++i) path_kinds_.push_back(RowKind::Torque);
  for (const auto& g : geometry_rows_) path_kinds_.push_back(g.kind);
  for (std::size_t i = 0; i < load_rows_.size(); ++i) path_kinds_.push_back(RowKind::CarriedMass);
}

WaypointWorkspace::WaypointWorkspace(const WaypointModel& model)
    : kin(model.chain()),
      axis_q(3, model.chain().numJoints()),
      axis_d(3, model.chain().numDesign()) {
  const int n = model.chain().numJoints(), m = model.chain().numDesign();
  frame_Jq.assign(model.endpointFrames().size(), Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n));
  frame_Jd.assign(model.endpointFrames().size(), Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, m));
  frame_J_ready.assign(model.endpointFrames().size(), 0);
  box_lo.assign(model.chain().segments.size(), Eigen::Vector3d::Zero());
  box_hi = box_lo;
  const int R = model.maxRows();
  rows.value.setZero(R);
  rows.lower.setZero(R);
  rows.upper.setZero(R);
  rows.Jq.setZero(R, n);
  rows.Jd.setZero(R, m);
}

int WaypointModel::numTargetRows(const task::Target& target) const {
  return kPositionRows + (target.tip_axis ? 1 : 0) + (target.rpy_deg ? 1 : 0);
}

RowKind WaypointModel::rowKind(const task::Target* target, int r) const {
  if (target) {
    if (r < kPositionRows) return RowKind::Position;
    if (r < numTargetRows(*target)) return target->tip_axis ? RowKind::TipAxis : RowKind::Rotation;
    r -= numTargetRows(*target);
  }
  return path_kinds_.at(r);
}

std::pair<int, int> WaypointModel::pathRowSegments(int r) const {
  const int g = r - static_cast<int>(torque_joints_.size());
  if (g < 0 || g >= static_cast<int>(geometry_rows_.size())) return {-1, -1};
  const GeometryRow& row = geometry_rows_.at(g);
  if (row.kind == RowKind::Obstacle) return {moving_segment_index_[row.first], -1};
  return {row.first, row.second};
}

void WaypointModel::evaluate(WaypointWorkspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& d,
                             const task::Target* target, RowGradients which, bool with_design_only,
                             const std::vector<char>* clearance_wanted) const {
  auto& kin = ws.kin;
  auto& rows = ws.rows;
  const bool any_gradient = which.which != RowGradients::Which::None;
  // The motion checker (clearance_wanted) reads the rows alone: no tool Jacobians, and
  // torques only for torque rows, not for the objective.
  const bool rows_only = clearance_wanted != nullptr;
  kinematics::forwardKinematics(chain_, kin, q, d);
  if (!rows_only || target) kinematics::toolJacobians(chain_, kin);
  // The seeder's hinges read the torques only through the torque rows, and their
  // gradients only where a row is violated, which is rare.
  const bool hinges = which.which == RowGradients::Which::Hinges;
  if (hinges) {
    if (!chain_.bodies.empty() && !torque_joints_.empty()) {
      kinematics::gravityTorques(chain_, kin, task_.gravity, false);
      for (const int j : torque_joints_)
        if (std::abs(kin.tau[j]) > margins_.torque * chain_.joints[j].continuous_torque) {
          kinematics::gravityTorques(chain_, kin, task_.gravity, true);
          break;
        }
    }
  } else if (!chain_.bodies.empty() && (!torque_joints_.empty() || (!rows_only && task_.objective.torque > 0.0))) {
    kinematics::gravityTorques(chain_, kin, task_.gravity, any_gradient);
  }
  std::fill(ws.frame_J_ready.begin(), ws.frame_J_ready.end(), 0);
  // Endpoint slot i's point Jacobians, computed the first time a row needs them.
  auto frameJacobians = [&](int i) {
    if (ws.frame_J_ready[i]) return;
    const int f = endpoint_frames_[i];
    kinematics::pointJacobian(chain_, kin, f, kin.p[f], ws.frame_Jq[i], ws.frame_Jd[i]);
    ws.frame_J_ready[i] = 1;
  };
  // Whether row r (its value and bounds just written) gets its gradient.
  std::size_t next_listed = 0;
  const int target_rows = target ? numTargetRows(*target) : 0;
  auto wanted = [&](int r) {
    switch (which.which) {
      case RowGradients::Which::None: return false;
      case RowGradients::Which::All: return true;
      case RowGradients::Which::Listed: {
        const auto& list = *which.listed;
        while (next_listed < list.size() && list[next_listed] < r) ++next_listed;
        return next_listed < list.size() && list[next_listed] == r;
      }
      case RowGradients::Which::Hinges:
        if (r < target_rows) return false;
        [[fallthrough]];
      case RowGradients::Which::Violated:
        return rows.value[r] < rows.lower[r] || rows.value[r] > rows.upper[r];
    }
    return true;
  };

  int r = 0;
  const int tool = chain_.toolFrame();
  if (target) {
    // Position: slabs in metres along fixed directions, linear in the tool position and
    // scaled like the clearance rows, out to the tolerance itself, then the ball. The
    // ball as |e|^2 / (2 m tol) <= m tol / 2 took Ipopt 2.6x the iterations beside the
    // slabs; as the norm, smoothed by delta so that its curvature stays below 1 / delta,
    // 1.4x (bench/README.md), paid only where a start lies outside the polytope
    // inscribed in the ball (DesignProblem::nearRows).
    const Eigen::Vector3d e = kin.p[tool] - target->position;
    const double tol_p = target->tolerance.position;
    for (int k = 0; k < kPositionSlabs; ++k, ++r) {
      const Eigen::Vector3d& n = positionDirection(k);
      rows.value[r] = n.dot(e);
      rows.lower[r] = -tol_p;
      rows.upper[r] = tol_p;
      if (wanted(r)) {
        setTimes(rows.Jq.row(r), n, kin.Jq.topRows<3>());
        setTimes(rows.Jd.row(r), n, kin.Jd.topRows<3>());
      }
    }
    const double radius = margins_.position * tol_p, delta = kBallSmoothing * radius;
    rows.value[r] = std::sqrt(e.squaredNorm() + delta * delta);
    rows.lower[r] = -kInf;
    rows.upper[r] = std::sqrt(radius * radius + delta * delta);
    if (wanted(r)) {
      const Eigen::Vector3d w = e / rows.value[r];
      setTimes(rows.Jq.row(r), w, kin.Jq.topRows<3>());
      setTimes(rows.Jd.row(r), w, kin.Jd.topRows<3>());
    }
    ++r;
    const double tol_a = target->tolerance.angle_deg * kDeg;
    const double upper_a = 1.0 - std::cos(margins_.angle * tol_a);
    if (target->tip_axis) {
      const Eigen::Vector3d& n = *target->tip_axis;
      rows.value[r] = 1.0 - kin.R[tool].col(2).dot(n);
      rows.lower[r] = -kInf;
      rows.upper[r] = upper_a;
      if (wanted(r)) {
        // d(z . n) = (omega x z) . n = omega . (z x n)
        const Eigen::Vector3d w = -kin.R[tool].col(2).cross(n);
        setTimes(rows.Jq.row(r), w, kin.Jq.bottomRows<3>());
        setTimes(rows.Jd.row(r), w, kin.Jd.bottomRows<3>());
      }
      ++r;
    }
    if (target->rpy_deg) {
      // (3 - tr(R_T^T R)) / 2 = 1 - cos(angle): the same scale as the tip-axis row.
      const Eigen::Matrix3d RT = math::rotationFromRpy(*target->rpy_deg * kDeg);
      const Eigen::Matrix3d M = kin.R[tool] * RT.transpose();
      rows.value[r] = 0.5 * (3.0 - M.trace());
      rows.lower[r] = -kInf;
      rows.upper[r] = upper_a;
      if (wanted(r)) {
        // d tr(M) = omega . a for dM = [omega]x M.
        const Eigen::Vector3d a(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
        setTimes(rows.Jq.row(r), -0.5 * a, kin.Jq.bottomRows<3>());
        setTimes(rows.Jd.row(r), -0.5 * a, kin.Jd.bottomRows<3>());
      }
      ++r;
    }
  }
  for (const int j : torque_joints_) {
    const double limit = margins_.torque * chain_.joints[j].continuous_torque;
    rows.value[r] = kin.tau[j];
    rows.lower[r] = -limit;
    rows.upper[r] = limit;
    if (wanted(r)) {
      rows.Jq.row(r) = kin.dtau_dq.row(j);
      rows.Jd.row(r) = kin.dtau_dd.row(j);
    }
    ++r;
  }
  const int geometry_count = static_cast<int>(geometry_rows_.size()) - (with_design_only ? 0 : design_only_geometry_);
  const int first_geometry = r - target_rows;  // its path row index
  const bool box_bounds = hinges;
  if (box_bounds)
    for (std::size_t s = 0; s < chain_.segments.size(); ++s) {
      const Eigen::Vector3d &a = kin.p[chain_.segments[s].from], &b = kin.p[chain_.segments[s].to];
      ws.box_lo[s] = a.cwiseMin(b);
      ws.box_hi[s] = a.cwiseMax(b);
    }
  for (int g = 0; g < geometry_count; ++g, ++r) {
    const GeometryRow& row = geometry_rows_[g];
    if (clearance_wanted && !(*clearance_wanted)[first_geometry + g]) continue;
    if (row.kind == RowKind::Obstacle) {
      const SegmentRef& s = moving_segments_[row.first];
      const Eigen::Vector3d& a = kin.p[endpoint_frames_[s.a]];
      const Eigen::Vector3d& b = kin.p[endpoint_frames_[s.b]];
      const auto dist = scene::segmentDistance(a, b, scene_.shapes()[row.second]);
      rows.value[r] = dist.distance;
      rows.lower[r] = row.clearance;
      rows.upper[r] = kInf;
      if (wanted(r)) {
        frameJacobians(s.a);
        frameJacobians(s.b);
        setTimes(rows.Jq.row(r), dist.d_a, ws.frame_Jq[s.a]);
        addTimes(rows.Jq.row(r), dist.d_b, ws.frame_Jq[s.b]);
        setTimes(rows.Jd.row(r), dist.d_a, ws.frame_Jd[s.a]);
        addTimes(rows.Jd.row(r), dist.d_b, ws.frame_Jd[s.b]);
      }
      continue;
    }
    const auto& s1 = chain_.segments[row.first];
    const auto& s2 = chain_.segments[row.second];
    const int a1 = frame_slot_[s1.from], b1 = frame_slot_[s1.to], a2 = frame_slot_[s2.from], b2 = frame_slot_[s2.to];
    rows.lower[r] = selfClearance(chain_, row.first, row.second, task_.clearance, margins_.clearance);
    rows.upper[r] = kInf;
    // Most pairs of an arm are far apart: when their bounding boxes already clear, the
    // row's bound is a lower bound of its value, which is all a hinge reads.
    if (box_bounds && geometry::boxGapSquared(ws.box_lo[row.first], ws.box_hi[row.first], ws.box_lo[row.second],
                                              ws.box_hi[row.second]) >= rows.lower[r] * rows.lower[r]) {
      rows.value[r] = rows.lower[r];
      continue;
    }
    const auto dist = geometry::segmentSegment(kin.p[s1.from], kin.p[s1.to], kin.p[s2.from], kin.p[s2.to]);
    rows.value[r] = dist.distance;
    if (wanted(r)) {
      for (const int e : {a1, b1, a2, b2}) frameJacobians(e);
      setTimes(rows.Jq.row(r), dist.d_a1, ws.frame_Jq[a1]);
      addTimes(rows.Jq.row(r), dist.d_b1, ws.frame_Jq[b1]);
      addTimes(rows.Jq.row(r), dist.d_a2, ws.frame_Jq[a2]);
      addTimes(rows.Jq.row(r), dist.d_b2, ws.frame_Jq[b2]);
      setTimes(rows.Jd.row(r), dist.d_a1, ws.frame_Jd[a1]);
      addTimes(rows.Jd.row(r), dist.d_b1, ws.frame_Jd[b1]);
      addTimes(rows.Jd.row(r), dist.d_a2, ws.frame_Jd[a2]);
      addTimes(rows.Jd.row(r), dist.d_b2, ws.frame_Jd[b2]);
    }
  }
  if (with_design_only)
    for (const LoadRow& l : load_rows_) {
      rows.value[r] = l.limit.max_mass - model::carriedMass(chain_, l.limit.module, d);
      rows.lower[r] = margins_.carried_mass;
      rows.upper[r] = kInf;
      if (wanted(r)) {
        rows.Jq.row(r).setZero();
        rows.Jd.row(r) = -l.gradient;
      }
      ++r;
    }
  rows.count = r;
}

double WaypointModel::requiredClearance(int segment, int obstacle) const {
  const task::ObstacleType type = scene_.shapes()[obstacle].type;
  const bool plane = type == task::ObstacleType::Ground || type == task::ObstacleType::Halfspace;
  return chain_.fixedToMount(segment) && plane ? 0.0 : chain_.capsuleRadius(segment, task_.clearance);
}

std::vector<WaypointModel::FixedClash> WaypointModel::fixedClashes() const {
  kinematics::ChainWorkspace kin(chain_);  // these segments come before every variable
  kinematics::forwardKinematics(chain_, kin, Eigen::VectorXd::Zero(chain_.numJoints()),
                                0.5 * (chain_.designLower() + chain_.designUpper()));
  std::vector<FixedClash> out;
  for (const int s : constant_segments_) {
    const auto& seg = chain_.segments[s];
    for (int o = 0; o < static_cast<int>(scene_.shapes().size()); ++o) {
      const double d = scene::segmentDistance(kin.p[seg.from], kin.p[seg.to], scene_.shapes()[o]).distance;
      if (d < requiredClearance(s, o)) out.push_back({s, seg.module, o, requiredClearance(s, o) - d});
    }
  }
  return out;
}

}  // namespace modsynth::constraints
