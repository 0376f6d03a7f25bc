#include "modsynth/verify/motion_check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace modsynth::verify {
namespace {
// Rest at the ends: what 17 significant digits leave of an exact zero.
constexpr double kRest = 1e-9;
}  // namespace

Eigen::Vector3d cubicHermite(double p0, double v0, double p1, double v1, double h, double s) {
  // p(x) = c0 + c1 x + c2 x^2 + c3 x^3 in x = s / h, with derivatives scaled by h.
  const double V0 = v0 * h, V1 = v1 * h, D = p1 - p0;
  const double c2 = 3.0 * D - 2.0 * V0 - V1, c3 = -2.0 * D + V0 + V1;
  const double x = s / h;
  const double p = p0 + x * (V0 + x * (c2 + x * c3));
  const double dp = V0 + x * (2.0 * c2 + x * 3.0 * c3);
  const double ddp = 2.0 * c2 + 6.0 * c3 * x;
  return {p, dp / h, ddp / (h * h)};
}

MotionVerdict checkMotion(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::VectorXd>& qd, const std::vector<Eigen::VectorXd>& qdd,
                          const MotionLimits& limits) {
  MotionVerdict out;
  auto fail = [&](std::string why) {
    if (out.why.empty()) out.why = std::move(why);
  };
  const std::size_t rows = q.size();
  if (rows == 0 || t.size() != rows || qd.size() != rows || qdd.size() != rows) {
    out.why = "no rows, or columns of different lengths";
    return out;
  }
  const int n = static_cast<int>(limits.speed.size());
  const bool limited = limits.lower.size() == n && limits.upper.size() == n;
  const bool torqued = limits.torque.size() == n && limits.torques && (limits.torque.array() > 0.0).any();
  auto note = [&](int j, double p, double v, double a) {
    out.max_speed_ratio = std::max(out.max_speed_ratio, std::abs(v) / limits.speed[j]);
    out.max_acceleration_ratio = std::max(out.max_acceleration_ratio, std::abs(a) / limits.acceleration[j]);
    if (limited) out.max_limit_excess = std::max({out.max_limit_excess, limits.lower[j] - p, p - limits.upper[j]});
  };
  auto noteTorque = [&](double time, const Eigen::VectorXd& p, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
    const Eigen::VectorXd tau = limits.torques(p, v, a);
    for (int j = 0; j < n; ++j) {
      if (!(limits.torque[j] > 0.0)) continue;
      const double r = std::abs(tau[j]) / limits.torque[j];
      if (r > out.max_torque_ratio) out.max_torque_ratio = r, out.max_torque_joint = j, out.max_torque_time = time;
    }
  };
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(n);
  double rest_torque = 0.0;  // the worst static torque ratio at a row where the arm stops
  int rest_row = -1;
  for (std::size_t k = 0; k < rows; ++k) {
    for (int j = 0; j < n; ++j) note(j, q[k][j], qd[k][j], qdd[k][j]);
    if (!torqued) continue;
    noteTorque(t[k], q[k], qd[k], qdd[k]);
    if (qd[k].cwiseAbs().maxCoeff() > kRest) continue;
    const Eigen::VectorXd tau = limits.torques(q[k], still, still);
    for (int j = 0; j < n; ++j)
      if (limits.torque[j] > 0.0 && std::abs(tau[j]) / limits.torque[j] > rest_torque)
        rest_torque = std::abs(tau[j]) / limits.torque[j], rest_row = static_cast<int>(k);
  }
  if (rest_torque > 1.0)
    fail(fmt::format("row {}: at rest, a joint needs {:.3f} of its torque limit to hold the arm", rest_row + 2,
                     rest_torque));
  for (const std::size_t k : {std::size_t{0}, rows - 1})
    if (qd[k].cwiseAbs().maxCoeff() > kRest) fail(fmt::format("row {}: not at rest", k + 2));
  Eigen::VectorXd p(n), v(n), a(n);
  for (std::size_t k = 0; k + 1 < rows; ++k) {
    const double h = t[k + 1] - t[k];
    if (!(h > 0.0)) {
      fail(fmt::format("row {}: time does not increase", k + 3));
      continue;
    }
    // Up to the next row: there the acceleration that led to it still holds (it steps at
    // the row), so the torque's left limit is a sample too.
    for (int i = 1; i <= kSamplesBetweenRows; ++i) {
      const double s = h * i / kSamplesBetweenRows;
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d m = cubicHermite(q[k][j], qd[k][j], q[k + 1][j], qd[k + 1][j], h, s);
        note(j, m[0], m[1], m[2]);
        p[j] = m[0], v[j] = m[1], a[j] = m[2];
      }
      if (torqued && i % (kSamplesBetweenRows / kTorqueSamplesBetweenRows) == 0) noteTorque(t[k] + s, p, v, a);
    }
  }
  if (out.max_speed_ratio > 1.0) fail(fmt::format("a joint reaches {:.4f} of its speed limit", out.max_speed_ratio));
  if (out.max_acceleration_ratio > 1.0)
    fail(fmt::format("a joint reaches {:.4f} of its acceleration limit", out.max_acceleration_ratio));
  if (out.max_limit_excess > 0.0)
    fail(fmt::format("a joint passes its position limits by {:.3g} rad", out.max_limit_excess));
  if (out.max_torque_ratio > 1.0)
    fail(fmt::format("joint_{} needs {:.3f} of its torque limit at t = {:.3f} s", out.max_torque_joint + 1,
                     out.max_torque_ratio, out.max_torque_time));
  out.ok = out.why.empty();
  return out;
}

}  // namespace modsynth::verify
