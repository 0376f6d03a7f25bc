#include "modsynth/synth/target_seeder.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "modsynth/kinematics/jacobians.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/model/joint_range.hpp"

namespace modsynth::synth {

constexpr double kDeg = math::kDegToRad;

TargetSeeder::TargetSeeder(const constraints::WaypointModel& model, SeedOptions options)
    : model_(model),
      options_(options),
      n_(model.chain().numJoints()),
      m_(model.chain().numDesign()),
      T_(static_cast<int>(model.task().targets.size())) {
  for (int j = 0; j < n_; ++j)
    if (model::isLimited(model.chain().joints[j].limits())) limited_joints_.push_back(j);
  for (int p = 0; p < model.numPathRows(); ++p)
    torque_row_.push_back(model.rowKind(nullptr, p) == constraints::RowKind::Torque);
  for (const auto& t : model.task().targets) {
    target_offset_.push_back(residuals_);
    residuals_ += 3 + (t.tip_axis ? 3 : 0) + (t.rpy_deg ? 9 : 0) + model.numPathRows() +
                  static_cast<int>(limited_joints_.size());
  }
}

bool TargetSeeder::residuals(const Eigen::VectorXd& z, constraints::WaypointWorkspace& ws, Eigen::VectorXd& r,
                             std::vector<SeedJacobianBlock>* J) const {
  const auto& targets = model_.task().targets;
  const Eigen::VectorXd d = z.head(m_);
  const bool grad = J != nullptr;
  if (grad) J->resize(T_);
  r.resize(residuals_);
  bool feasible = true;
  const int tool = model_.chain().toolFrame();
  for (int i = 0; i < T_; ++i) {
    const task::Target& t = targets[i];
    // Row gradients only for the violated hinges: the target residuals below take theirs
    // from the tool Jacobians.
    model_.evaluate(ws, z.segment(m_ + i * n_, n_), d, &t,
                    grad ? constraints::RowGradients::hinges() : constraints::RowGradients::none());
    const auto& kin = ws.kin;
    const auto& rows = ws.rows;
    int k = target_offset_[i];
    const int block_rows = (i + 1 < T_ ? target_offset_[i + 1] : residuals_) - k;
    SeedJacobianBlock* block = grad ? &(*J)[i] : nullptr;
    if (grad) {
      if (block->J.rows() < block_rows || block->J.cols() != m_ + n_) block->J.resize(block_rows, m_ + n_);
      block->residual.clear();
    }
    // Appends the gradient rows of residuals k .. k + Jq.rows() - 1. Expressions, not
    // Refs: a Ref to a scaled block would be a temporary on the heap.
    auto put = [&](const auto& Jq, const auto& Jd) {
      block->J.block(block->rows(), 0, Jd.rows(), m_) = Jd;
      block->J.block(block->rows(), m_, Jq.rows(), n_) = Jq;
      for (int e = 0; e < Jq.rows(); ++e) block->residual.push_back(k + e);
    };
    const double sp = 1.0 / t.tolerance.position;
    r.segment<3>(k) = sp * (kin.p[tool] - t.position);
    if (grad) put(sp * kin.Jq.topRows<3>(), sp * kin.Jd.topRows<3>());
    k += 3;
    const double sa = 1.0 / (t.tolerance.angle_deg * kDeg);
    if (t.tip_axis) {
      r.segment<3>(k) = sa * (kin.R[tool].col(2) - *t.tip_axis);
      if (grad) {
        kinematics::tipAxisJacobian(model_.chain(), kin, ws.axis_q, ws.axis_d);
        put(sa * ws.axis_q, sa * ws.axis_d);
      }
      k += 3;
    }
    if (t.rpy_deg) {
      const Eigen::Matrix3d RT = math::rotationFromRpy(*t.rpy_deg * kDeg);
      const Eigen::Matrix3d& R = kin.R[tool];
      for (int c = 0; c < 3; ++c, k += 3) {
        r.segment<3>(k) = sa * (R.col(c) - RT.col(c));
        if (grad) {
          // d R.col(c) = omega x R.col(c) = -[R.col(c)]x omega
          Eigen::Matrix3d skew;
          const Eigen::Vector3d v = R.col(c);
          skew << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
          put(-sa * skew * kin.Jq.bottomRows<3>(), -sa * skew * kin.Jd.bottomRows<3>());
        }
      }
    }
    const int first_path = model_.numTargetRows(t);
    for (int p = 0; p < model_.numPathRows(); ++p, ++k) {
      const int row = first_path + p;
      const double w = torque_row_[p] ? options_.torque_weight / std::max(1e-9, rows.upper[row])
                                      : sp * options_.clearance_weight;
      const double below = rows.lower[row] - rows.value[row], above = rows.value[row] - rows.upper[row];
      r[k] = 0.0;
      if (below > 0.0) {
        r[k] = w * below;
        if (grad) put(-w * rows.Jq.row(row), -w * rows.Jd.row(row));
      } else if (above > 0.0) {
        r[k] = w * above;
        if (grad) put(w * rows.Jq.row(row), w * rows.Jd.row(row));
      }
      feasible = feasible && below <= constraints::kRowSlack && above <= constraints::kRowSlack;
    }
    for (const int j : limited_joints_) {
      const double v =
          model::turnViolation(z[m_ + i * n_ + j], model::searchRange(model_.chain().joints[j].limits()));
      r[k] = options_.joint_limit_weight * v;
      if (grad && v != 0.0) {
        block->J.row(block->rows()).setZero();
        block->J(block->rows(), m_ + j) = options_.joint_limit_weight;
        block->residual.push_back(k);
      }
      feasible = feasible && std::abs(v) <= constraints::kRowSlack;
      ++k;
    }
    for (int row = 0; row < first_path; ++row)
      feasible = feasible && rows.value[row] >= rows.lower[row] - constraints::kRowSlack &&
                 rows.value[row] <= rows.upper[row] + constraints::kRowSlack;
  }
  return feasible;
}

SeedResult TargetSeeder::run(const Eigen::VectorXd& d0, const std::vector<Eigen::VectorXd>& q0,
                             constraints::WaypointWorkspace& ws, const run::Termination& termination) const {
  const Eigen::VectorXd lo = model_.chain().designLower(), hi = model_.chain().designUpper();
  const int N = m_ + T_ * n_;
  Eigen::VectorXd z(N);
  z.head(m_) = d0.cwiseMax(lo).cwiseMin(hi);
  for (int i = 0; i < T_; ++i) z.segment(m_ + i * n_, n_) = q0[i];

  Eigen::VectorXd r, r_new, z_new, step(N);
  std::vector<SeedJacobianBlock> J, J_new;
  bool feasible = residuals(z, ws, r, &J);
  double cost = 0.5 * r.squaredNorm();
  double lambda = 1e-3;
  int it = 0, stalled = 0;
  // The normal equations are an arrowhead: target i couples only d and q_i. Per target
  // the blocks JtJ_i = [A_dd,i A_dq,i; A_qd,i A_qq,i] and g_i; the step comes from the
  // Schur complement on d, in time linear in the number of targets.
  std::vector<Eigen::MatrixXd> Aqq(T_), Aqd(T_);
  std::vector<Eigen::VectorXd> gq(T_);
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> Qinv(T_);
  Eigen::MatrixXd Add(m_, m_), S(m_, m_);
  Eigen::VectorXd gd(m_), rhs(m_);
  // Scratch sized once: the loop below would otherwise allocate on every iteration.
  Eigen::MatrixXd JtJ(m_ + n_, m_ + n_), damped_Q(n_, n_), QA(n_, m_), Sh(m_, m_);
  Eigen::VectorXd gi(m_ + n_), Qg(n_), Aq_dd(n_), dd(m_), rh(m_), ri(residuals_);
  Eigen::LDLT<Eigen::MatrixXd> S_ldlt(m_);
  std::vector<char> held;  // design variables held on their bound this iteration
  // Run on past the first feasible point, to a residual well inside the tolerances:
  // the written URDF rounds, and the NLP starts better from a centred point.
  constexpr double kConverged = 1e-12;
  for (; it < options_.max_iterations && cost > kConverged && !termination.stop(); ++it) {
    Add.setZero();
    gd.setZero();
    for (int i = 0; i < T_; ++i) {
      const int active = J[i].rows();
      const auto Ji = J[i].J.topRows(active);
      for (int e = 0; e < active; ++e) ri[e] = r[J[i].residual[e]];
      // A few rows of m + n columns: the coefficient-wise product beats a blocked one.
      JtJ.noalias() = Ji.transpose().lazyProduct(Ji);
      gi.noalias() = Ji.transpose() * ri.head(active);
      Add += JtJ.topLeftCorner(m_, m_);
      gd += gi.head(m_);
      Aqd[i] = JtJ.bottomLeftCorner(n_, m_);
      Aqq[i] = JtJ.bottomRightCorner(n_, n_);
      gq[i] = gi.tail(n_);
    }
    // Levenberg-Marquardt damping of every diagonal entry.
    auto damp = [&](Eigen::MatrixXd& A) { A.diagonal() += lambda * (A.diagonal().array() + 1e-6).matrix(); };
    S = Add;
    damp(S);
    rhs = -gd;
    for (int i = 0; i < T_; ++i) {
      damped_Q = Aqq[i];
      damp(damped_Q);
      Qinv[i].compute(damped_Q);
      if (m_ == 0) continue;  // no design variables (a module set's arm): the targets alone
      QA = Qinv[i].solve(Aqd[i]);
      S.noalias() -= Aqd[i].transpose() * QA;
      Qg = Qinv[i].solve(gq[i]);
      rhs.noalias() += Aqd[i].transpose() * Qg;
    }
    // A design variable on its bound that the step would push further out is held
    // there (projected Newton): clamping such a step afterwards leaves a poor direction
    // for the free variables, and the run crawls along the bound.
    held.assign(m_, 0);
    if (m_ > 0) dd = S_ldlt.compute(S).solve(rhs);
    else dd.resize(0);
    for (int pass = 0; pass < m_; ++pass) {
      bool more = false;
      for (int j = 0; j < m_; ++j) {
        if (held[j]) continue;
        if ((z[j] <= lo[j] && dd[j] < 0.0) || (z[j] >= hi[j] && dd[j] > 0.0)) held[j] = 1, more = true;
      }
      if (!more) break;
      Sh = S;
      rh = rhs;
      for (int j = 0; j < m_; ++j) {
        if (!held[j]) continue;
        Sh.row(j).setZero();
        Sh.col(j).setZero();
        Sh(j, j) = 1.0;
        rh[j] = 0.0;
      }
      dd = S_ldlt.compute(Sh).solve(rh);
    }
    step.head(m_) = dd;
    for (int i = 0; i < T_; ++i) {
      if (m_ > 0) Aq_dd.noalias() = Aqd[i] * dd;
      else Aq_dd.setZero(n_);
      Qg = -gq[i] - Aq_dd;
      step.segment(m_ + i * n_, n_) = Qinv[i].solve(Qg);
    }
    z_new = z + step;
    z_new.head(m_) = z_new.head(m_).cwiseMax(lo).cwiseMin(hi);
    // With the Jacobian: most trial steps are taken, and then it is the next one's.
    const bool feasible_new = residuals(z_new, ws, r_new, &J_new);
    const double c_new = 0.5 * r_new.squaredNorm();
    if (c_new < cost) {
      stalled = (cost - c_new) < 1e-6 * cost ? stalled + 1 : 0;
      z.swap(z_new);
      r.swap(r_new);
      J.swap(J_new);
      feasible = feasible_new;
      cost = c_new;
      lambda = std::max(lambda / 3.0, 1e-9);
      if (stalled >= 5) break;  // converged, or a local minimum that is not a solution
    } else {
      lambda *= 4.0;
      if (lambda > 1e8) break;
    }
  }
  SeedResult out;
  out.cost = cost;
  out.feasible = feasible;
  out.iterations = it;
  out.d = z.head(m_);
  for (int i = 0; i < T_; ++i) out.q.push_back(z.segment(m_ + i * n_, n_));
  return out;
}

}  // namespace modsynth::synth
