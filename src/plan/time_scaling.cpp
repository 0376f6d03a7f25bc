#include "modsynth/plan/time_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace modsynth::plan {

namespace {
// Peaks of the minimum-jerk profile: s'(1/2) and s''(1/2 - sqrt(3)/6).
constexpr double kPeakRate = 1.875;
const double kPeakCurvature = 10.0 / std::sqrt(3.0);
}  // namespace

double minimumJerk(double tau) { return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)); }
double minimumJerkRate(double tau) { return 30.0 * tau * tau * (1.0 + tau * (-2.0 + tau)); }
double minimumJerkCurvature(double tau) { return tau * (60.0 + tau * (-180.0 + 120.0 * tau)); }

JointLimits jointLimits(const model::Chain& chain) {
  const int n = chain.numJoints();
  JointLimits out{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    out.speed[j] = chain.joints[j].max_speed > 0.0 ? chain.joints[j].max_speed : model::kDefaultMaxSpeed;
    out.acceleration[j] =
        chain.joints[j].max_acceleration > 0.0 ? chain.joints[j].max_acceleration : model::kDefaultMaxAcceleration;
  }
  return out;
}

TimedPath timePath(const std::vector<Eigen::VectorXd>& vertices, const JointLimits& limits,
                   double max_row_interval) {
  if (!(max_row_interval > 0.0)) throw std::invalid_argument("timePath: row interval must be > 0");
  TimedPath out;
  out.vertex_row.assign(vertices.size(), -1);
  if (vertices.empty()) return out;
  const int n = static_cast<int>(vertices.front().size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  auto addRow = [&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    out.t.push_back(t);
    out.q.push_back(q);
    out.qd.push_back(qd);
    out.qdd.push_back(qdd);
  };
  addRow(0.0, vertices.front(), zero, zero);
  out.vertex_row[0] = 0;
  double t0 = 0.0;
  for (std::size_t k = 1; k < vertices.size(); ++k) {
    const Eigen::VectorXd& a = vertices[k - 1];
    const Eigen::VectorXd& b = vertices[k];
    const Eigen::VectorXd delta = b - a;
    double T = 0.0;
    for (int j = 0; j < n; ++j) {
      const double L = std::abs(delta[j]);
      T = std::max({T, kPeakRate * L / (kLimitMargin * limits.speed[j]),
                    std::sqrt(kPeakCurvature * L / (kLimitMargin * limits.acceleration[j]))});
    }
    if (!(T > 0.0)) {  // a repeated vertex: the same row
      out.vertex_row[k] = static_cast<int>(out.t.size()) - 1;
      continue;
    }
    const int rows = std::max(1, static_cast<int>(std::ceil(T / max_row_interval)));
    for (int i = 1; i <= rows; ++i) {
      const double tau = static_cast<double>(i) / rows;
      if (i == rows) {
        addRow(t0 + T, b, zero, zero);
      } else {
        addRow(t0 + tau * T, a + minimumJerk(tau) * delta, (minimumJerkRate(tau) / T) * delta,
               (minimumJerkCurvature(tau) / (T * T)) * delta);
      }
    }
    t0 += T;
    out.vertex_row[k] = static_cast<int>(out.t.size()) - 1;
  }
  return out;
}

}  // namespace modsynth::plan
