#include "modsynth/synth/design_problem.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "modsynth/model/joint_range.hpp"

namespace modsynth::synth {

constexpr double kJointBound = model::kJointSpan;  // the bound of a joint without limits

DesignProblem::DesignProblem(const constraints::WaypointModel& model)
    : model_(model),
      n_(model.chain().numJoints()),
      m_(model.chain().numDesign()),
      per_gap_(model.task().waypoints_per_target) {
  const auto& targets = model.task().targets;
  const int T = static_cast<int>(targets.size());
  W_ = (T - 1) * (per_gap_ + 1) + 1;
  waypoint_target_.assign(W_, -1);
  for (int i = 0; i < T; ++i) waypoint_target_[targetWaypoint(i)] = i;
  layRows();
}

int DesignProblem::modelRows(int k) const {
  const int t = waypoint_target_[k];
  return model_.numPathRows(k == 0) + (t >= 0 ? model_.numTargetRows(model_.task().targets[t]) : 0);
}

void DesignProblem::layRows() {
  row_offset_.assign(W_ + 1, 0);
  for (int k = 0; k < W_; ++k)
    row_offset_[k + 1] = row_offset_[k] + (kept_.empty() ? modelRows(k) : static_cast<int>(kept_[k].size()));
}

DesignProblem DesignProblem::nearRows(const Eigen::VectorXd& x, double near, const DesignProblem* extra) const {
  DesignProblem out(model_);
  out.kept_.assign(W_, {});
  constraints::WaypointWorkspace ws(model_);
  const auto& targets = model_.task().targets;
  for (int k = 0; k < W_; ++k) {
    const int t = waypoint_target_[k];
    const task::Target* target = t >= 0 ? &targets[t] : nullptr;
    model_.evaluate(ws, x.segment(m_ + k * n_, n_), x.head(m_), target, false, k == 0);
    bool polytope = false;
    if (target && (!extra || extra->inPolytope(k))) {
      // Within Ipopt's tolerance, as a solve on the polytope leaves it.
      const double slab = model_.positionPolytopeSlab(*target) + constraints::kRowSlack;
      polytope = true;
      for (int r = 0; r < constraints::kPositionSlabs; ++r) polytope = polytope && std::abs(ws.rows.value[r]) <= slab;
    }
    for (int r = 0; r < ws.rows.count; ++r) {
      if (polytope && r == constraints::kPositionBallRow) continue;  // inPolytope(k) reads this
      const auto kind = model_.rowKind(target, r);
      const bool clearance = kind == constraints::RowKind::Obstacle || kind == constraints::RowKind::SelfCollision;
      if (!clearance || ws.rows.value[r] - ws.rows.lower[r] < near || (extra && extra->keeps(k, r)))
        out.kept_[k].push_back(r);
    }
  }
  out.layRows();
  return out;
}

bool DesignProblem::keeps(int k, int r) const {
  return kept_.empty() || std::binary_search(kept_[k].begin(), kept_[k].end(), r);
}

std::pair<double, double> DesignProblem::bounds(int k, int r, const constraints::WaypointRows& rows) const {
  if (r < constraints::kPositionSlabs && inPolytope(k)) {
    const double slab = model_.positionPolytopeSlab(model_.task().targets[waypoint_target_[k]]);
    return {-slab, slab};
  }
  return {rows.lower[r], rows.upper[r]};
}

ProblemWorkspace::ProblemWorkspace(const DesignProblem& p)
    : wp(p.model()),
      tool(p.numWaypoints()),
      tool_Jq(p.numWaypoints(), Eigen::Matrix<double, 3, Eigen::Dynamic>(3, p.numJoints())),
      tool_Jd(p.numWaypoints(), Eigen::Matrix<double, 3, Eigen::Dynamic>(3, p.numDesign())),
      tau(p.numWaypoints(), Eigen::VectorXd(p.numJoints())),
      tau_q(p.numWaypoints(), Eigen::MatrixXd(p.numJoints(), p.numJoints())),
      tau_d(p.numWaypoints(), Eigen::MatrixXd(p.numJoints(), p.numDesign())),
      dq(p.numJoints()),
      sin_dq(p.numJoints()),
      dJd(3, p.numDesign()) {}

void DesignProblem::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(numVariables());
  upper.resize(numVariables());
  lower.head(m_) = model_.chain().designLower();
  upper.head(m_) = model_.chain().designUpper();
  for (int j = 0; j < n_; ++j) {
    const model::Range r = model::searchRange(model_.chain().joints[j].limits());
    for (int k = 0; k < W_; ++k) {
      lower[m_ + k * n_ + j] = r.min;
      upper[m_ + k * n_ + j] = r.max;
    }
  }
}

void DesignProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  // Bounds do not depend on x: evaluate the rows once at a neutral point.
  ProblemWorkspace ws(*this);
  lower.resize(numConstraints());
  upper.resize(numConstraints());
  const Eigen::VectorXd d = 0.5 * (model_.chain().designLower() + model_.chain().designUpper());
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(n_);
  const auto& targets = model_.task().targets;
  for (int k = 0; k < W_; ++k) {
    const int t = waypoint_target_[k];
    model_.evaluate(ws.wp, q, d, t >= 0 ? &targets[t] : nullptr, false, k == 0);
    const int R = row_offset_[k + 1] - row_offset_[k];
    for (int i = 0; i < R; ++i) {
      const int r = kept_.empty() ? i : kept_[k][i];
      std::tie(lower[row_offset_[k] + i], upper[row_offset_[k] + i]) = bounds(k, r, ws.wp.rows);
    }
  }
}

void DesignProblem::jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows.clear();
  cols.clear();
  rows.reserve(numJacobianNonzeros());
  cols.reserve(numJacobianNonzeros());
  for (int k = 0; k < W_; ++k)
    for (int r = row_offset_[k]; r < row_offset_[k + 1]; ++r) {
      for (int c = 0; c < m_; ++c) rows.push_back(r), cols.push_back(c);
      for (int c = 0; c < n_; ++c) rows.push_back(r), cols.push_back(m_ + k * n_ + c);
    }
}

void DesignProblem::evaluate(const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const {
  out.g.resize(numConstraints());
  out.jac.resize(numJacobianNonzeros());
  for (int k = 0; k < W_; ++k) evaluateWaypoint(k, x, ws, out);
  sumObjective(x, ws, out);
}

void DesignProblem::evaluateMoved(const Eigen::VectorXd& x, const std::vector<char>& moved, ProblemWorkspace& ws,
                                  Evaluation& out) const {
  for (int k = 0; k < W_; ++k)
    if (moved[k]) evaluateWaypoint(k, x, ws, out);
  sumObjective(x, ws, out);
}

// Waypoint k's rows into out.g / out.jac, and what the objective needs of it into ws.
void DesignProblem::evaluateWaypoint(int k, const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const {
  const auto& task = model_.task();
  const int t = waypoint_target_[k];
  model_.evaluate(ws.wp, x.segment(m_ + k * n_, n_), x.head(m_), t >= 0 ? &task.targets[t] : nullptr,
                  kept_.empty() ? constraints::RowGradients::all() : constraints::RowGradients::only(kept_[k]), k == 0);
  const auto& rows = ws.wp.rows;
  const int R = row_offset_[k + 1] - row_offset_[k];
  Eigen::Index nz = static_cast<Eigen::Index>(row_offset_[k]) * (m_ + n_);
  for (int i = 0; i < R; ++i) {
    const int r = kept_.empty() ? i : kept_[k][i];
    out.g[row_offset_[k] + i] = rows.value[r];
    out.jac.segment(nz, m_) = rows.Jd.row(r).transpose();
    out.jac.segment(nz + m_, n_) = rows.Jq.row(r).transpose();
    nz += m_ + n_;
  }
  const auto& kin = ws.wp.kin;
  ws.tool[k] = kin.p[model_.chain().toolFrame()];
  ws.tool_Jq[k] = kin.Jq.topRows<3>();
  ws.tool_Jd[k] = kin.Jd.topRows<3>();
  if (task.objective.torque > 0.0) {
    ws.tau[k] = kin.tau;
    ws.tau_q[k] = kin.dtau_dq;
    ws.tau_d[k] = kin.dtau_dd;
  }
}

void DesignProblem::sumObjective(const Eigen::VectorXd& x, ProblemWorkspace& ws, Evaluation& out) const {
  const auto& w = model_.task().objective;
  out.grad.setZero(numVariables());
  out.f = 0.0;
  auto gq = [&](int k) { return out.grad.segment(m_ + k * n_, n_); };
  for (int k = 0; k + 1 < W_; ++k) {
    // Path (Eq. 6) and joint motion (Eq. 5) between waypoints k and k + 1.
    const Eigen::Vector3d e = ws.tool[k] - ws.tool[k + 1];
    out.f += w.path * e.squaredNorm();
    gq(k).noalias() += 2.0 * w.path * ws.tool_Jq[k].transpose() * e;
    gq(k + 1).noalias() -= 2.0 * w.path * ws.tool_Jq[k + 1].transpose() * e;
    ws.dJd = ws.tool_Jd[k] - ws.tool_Jd[k + 1];
    out.grad.head(m_).noalias() += 2.0 * w.path * ws.dJd.transpose() * e;
    ws.dq = x.segment(m_ + k * n_, n_) - x.segment(m_ + (k + 1) * n_, n_);
    out.f += w.joints * (1.0 - ws.dq.array().cos()).sum();
    ws.sin_dq = w.joints * ws.dq.array().sin();
    gq(k) += ws.sin_dq;
    gq(k + 1) -= ws.sin_dq;
  }
  if (w.torque > 0.0)
    for (int k = 0; k < W_; ++k) {  // Eq. 8
      out.f += w.torque * ws.tau[k].squaredNorm();
      gq(k).noalias() += 2.0 * w.torque * ws.tau_q[k].transpose() * ws.tau[k];
      out.grad.head(m_).noalias() += 2.0 * w.torque * ws.tau_d[k].transpose() * ws.tau[k];
    }
  for (int i = 0; i < m_; ++i)
    if (model_.chain().design[i].is_length) {
      out.f += w.length * x[i];
      out.grad[i] += w.length;
    }
}

Eigen::VectorXd DesignProblem::point(const Eigen::VectorXd& d, const std::vector<Eigen::VectorXd>& waypoints) const {
  Eigen::VectorXd x(numVariables());
  x.head(m_) = d;
  for (int k = 0; k < W_; ++k) x.segment(m_ + k * n_, n_) = waypoints.at(k);
  return x;
}

Eigen::VectorXd DesignProblem::pathThrough(const Eigen::VectorXd& d, const std::vector<Eigen::VectorXd>& target_q) const {
  auto wrap = [](double a) { return std::remainder(a, 2.0 * M_PI); };
  Eigen::VectorXd x(numVariables());
  x.head(m_) = d;
  std::vector<Eigen::VectorXd> q = target_q;
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i] = q[i].unaryExpr(wrap);
    if (i == 0) continue;
    for (int j = 0; j < n_; ++j) {
      double v = q[i - 1][j] + wrap(q[i][j] - q[i - 1][j]);
      if (std::abs(v) > kJointBound - 1e-9) v = wrap(v);
      q[i][j] = v;
    }
  }
  // A limited joint: each target's turn inside the limits nearest the previous target's.
  for (int j = 0; j < n_; ++j) {
    const model::Range limits = model_.chain().joints[j].limits();
    if (!model::isLimited(limits)) continue;
    const model::Range r = model::searchRange(limits);
    for (std::size_t i = 0; i < q.size(); ++i) q[i][j] = model::inRangeNear(q[i][j], r, i == 0 ? 0.0 : q[i - 1][j]);
  }
  for (int k = 0; k < W_; ++k) {
    int i = 0;
    while (i + 1 < static_cast<int>(q.size()) && targetWaypoint(i + 1) <= k) ++i;
    const int k0 = targetWaypoint(i);
    Eigen::VectorXd v = q[i];
    if (k > k0) v = q[i] + double(k - k0) / double(targetWaypoint(i + 1) - k0) * (q[i + 1] - q[i]);
    x.segment(m_ + k * n_, n_) = v;
  }
  return x;
}

double DesignProblem::maxViolation(const Eigen::VectorXd& x, ProblemWorkspace& ws) const {
  const auto& targets = model_.task().targets;
  double worst = 0.0;
  for (int j = 0; j < n_; ++j) {
    const model::Range r = model::searchRange(model_.chain().joints[j].limits());
    for (int k = 0; k < W_; ++k) worst = std::max({worst, r.min - x[m_ + k * n_ + j], x[m_ + k * n_ + j] - r.max});
  }
  for (int k = 0; k < W_; ++k) {
    const int t = waypoint_target_[k];
    model_.evaluate(ws.wp, x.segment(m_ + k * n_, n_), x.head(m_), t >= 0 ? &targets[t] : nullptr, false, k == 0);
    const auto& rows = ws.wp.rows;
    for (int r = 0; r < rows.count; ++r) {
      if (!keeps(k, r)) continue;
      const auto [lower, upper] = bounds(k, r, rows);
      worst = std::max({worst, lower - rows.value[r], rows.value[r] - upper});
    }
  }
  return worst;
}

}  // namespace modsynth::synth
