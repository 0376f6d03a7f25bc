#include "modsynth/synth/lagrangian_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel.hpp"

namespace modsynth::synth {

LagrangianHessian::LagrangianHessian(const DesignProblem& problem, int threads)
    : problem_(problem) {
  for (int t = 0; t < std::max(1, threads); ++t) scratch_.emplace_back(problem);
  problem.jacobianStructure(jac_row_, jac_col_);
  const int m = problem.numDesign(), n = problem.numJoints(), W = problem.numWaypoints();
  const int N = problem.numVariables();
  for (int i = 0; i < m; ++i) {  // a design variable's whole column
    groups_.push_back({i});
    moved_.emplace_back();
    for (int r = i; r < N; ++r) row_.push_back(r), col_.push_back(i), group_of_entry_.push_back(i);
  }
  std::vector<int> group_of_joint(static_cast<std::size_t>(N), -1);
  for (int colour = 0; colour < std::min(3, W); ++colour)
    for (int j = 0; j < n; ++j) {
      groups_.emplace_back();
      moved_.emplace_back(static_cast<std::size_t>(W), 0);
      for (int k = colour; k < W; k += 3) {
        const int c = m + k * n + j;
        groups_.back().push_back(c);
        moved_.back()[k] = 1;
        group_of_joint[c] = static_cast<int>(groups_.size()) - 1;
      }
    }
  // A joint's column below the diagonal: its own waypoint's later joints and the next
  // waypoint's joints (the objective's coupling).
  for (int k = 0; k < W; ++k)
    for (int j = 0; j < n; ++j) {
      const int c = m + k * n + j;
      const int last = std::min(N, m + (k + 2) * n);
      for (int r = c; r < last; ++r) row_.push_back(r), col_.push_back(c), group_of_entry_.push_back(group_of_joint[c]);
    }
}

void LagrangianHessian::lagrangianGradient(const DesignProblem::Evaluation& e, double sigma,
                                           const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::VectorXd& out,
                                           const DesignProblem::Evaluation* at, double kink) const {
  out = sigma * e.grad;
  for (std::size_t i = 0; i < jac_row_.size(); ++i) {
    double entry = e.jac[i];
    if (at && std::abs(entry - at->jac[i]) > kink) entry = at->jac[i];
    out[jac_col_[i]] += lambda[jac_row_[i]] * entry;
  }
}

void LagrangianHessian::values(const Eigen::VectorXd& x, const ProblemWorkspace& at_ws,
                               const DesignProblem::Evaluation& at, double sigma,
                               const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::Ref<Eigen::VectorXd> out) {
  static const double kRelativeStep = std::sqrt(std::numeric_limits<double>::epsilon());
  // Every group's moved values first (groups do not share a variable): the threads only read them.
  moved_x_ = x;
  for (const auto& group : groups_)
    for (const int c : group) moved_x_[c] = x[c] + kRelativeStep * std::max(1.0, std::abs(x[c]));
  step_ = moved_x_ - x;  // the steps as represented
  diff_.resize(x.size(), static_cast<Eigen::Index>(groups_.size()));
  lagrangianGradient(at, sigma, lambda, base_);
  runParallel(static_cast<int>(scratch_.size()), static_cast<int>(groups_.size()), [&](int worker, int g) {
    Scratch& s = scratch_[worker];
    s.xp = x;
    for (const int c : groups_[g]) s.xp[c] = moved_x_[c];
    if (moved_[g].empty()) {
      problem_.evaluate(s.xp, s.ws, s.eval);
    } else {
      s.ws = at_ws;
      s.eval = at;
      problem_.evaluateMoved(s.xp, moved_[g], s.ws, s.eval);
    }
    lagrangianGradient(s.eval, sigma, lambda, s.gradient, &at, kKinkCurvature * step_[groups_[g].front()]);
    diff_.col(static_cast<Eigen::Index>(g)) = s.gradient - base_;
  });
  for (int i = 0; i < numNonzeros(); ++i) out[i] = diff_(row_[i], group_of_entry_[i]) / step_[col_[i]];
}

}  // namespace modsynth::synth
