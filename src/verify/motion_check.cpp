#include "modsynth/verify/motion_check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace modsynth::verify {
namespace {
// Rest at the ends: what 17 significant digits leave of an exact zero.
constexpr double kRest = 1e-9;
}  // namespace

Eigen::Vector3d quinticHermite(double p0, double v0, double a0, double p1, double v1, double a1, double h, double s) {
  // p(x) = c0 + c1 x + ... + c5 x^5 in x = s / h, with derivatives scaled by h.
  const double V0 = v0 * h, V1 = v1 * h, A0 = a0 * h * h, A1 = a1 * h * h, D = p1 - p0;
  const double c0 = p0, c1 = V0, c2 = 0.5 * A0;
  const double c3 = 10.0 * D - 6.0 * V0 - 4.0 * V1 - 1.5 * A0 + 0.5 * A1;
  const double c4 = -15.0 * D + 8.0 * V0 + 7.0 * V1 + 1.5 * A0 - A1;
  const double c5 = 6.0 * D - 3.0 * V0 - 3.0 * V1 - 0.5 * A0 + 0.5 * A1;
  const double x = s / h;
  const double p = c0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5))));
  const double dp = c1 + x * (2.0 * c2 + x * (3.0 * c3 + x * (4.0 * c4 + x * 5.0 * c5)));
  const double ddp = 2.0 * c2 + x * (6.0 * c3 + x * (12.0 * c4 + x * 20.0 * c5));
  return {p, dp / h, ddp / (h * h)};
}

MotionVerdict checkMotion(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd,
                          const Eigen::VectorXd& speed, const Eigen::VectorXd& acceleration,
                          const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  MotionVerdict out;
  auto fail = [&](std::string why) {
    if (out.why.empty()) out.why = std::move(why);
  };
  const std::size_t rows = q.size();
  if (rows == 0 || t.size() != rows || qd.size() != rows || qdd.size() != rows) {
    out.why = "no rows, or columns of different lengths";
    return out;
  }
  const int n = static_cast<int>(speed.size());
  const bool limited = lower.size() == n && upper.size() == n;
  auto note = [&](int j, double p, double v, double a) {
    out.max_speed_ratio = std::max(out.max_speed_ratio, std::abs(v) / speed[j]);
    out.max_acceleration_ratio = std::max(out.max_acceleration_ratio, std::abs(a) / acceleration[j]);
    if (limited) out.max_limit_excess = std::max({out.max_limit_excess, lower[j] - p, p - upper[j]});
  };
  for (std::size_t k = 0; k < rows; ++k)
    for (int j = 0; j < n; ++j) note(j, q[k][j], qd[k][j], qdd[k][j]);
  for (const std::size_t k : {std::size_t{0}, rows - 1})
    if (qd[k].cwiseAbs().maxCoeff() > kRest || qdd[k].cwiseAbs().maxCoeff() > kRest)
      fail(fmt::format("row {}: not at rest", k + 2));
  for (std::size_t k = 0; k + 1 < rows; ++k) {
    const double h = t[k + 1] - t[k];
    if (!(h > 0.0)) {
      fail(fmt::format("row {}: time does not increase", k + 3));
      continue;
    }
    for (int j = 0; j < n; ++j)
      for (int i = 1; i < kSamplesBetweenRows; ++i) {
        const Eigen::Vector3d m = quinticHermite(q[k][j], qd[k][j], qdd[k][j], q[k + 1][j], qd[k + 1][j],
                                                 qdd[k + 1][j], h, h * i / kSamplesBetweenRows);
        note(j, m[0], m[1], m[2]);
      }
  }
  if (out.max_speed_ratio > 1.0) fail(fmt::format("a joint reaches {:.4f} of its speed limit", out.max_speed_ratio));
  if (out.max_acceleration_ratio > 1.0)
    fail(fmt::format("a joint reaches {:.4f} of its acceleration limit", out.max_acceleration_ratio));
  if (out.max_limit_excess > 0.0)
    fail(fmt::format("a joint passes its position limits by {:.3g} rad", out.max_limit_excess));
  out.ok = out.why.empty();
  return out;
}

}  // namespace modsynth::verify
