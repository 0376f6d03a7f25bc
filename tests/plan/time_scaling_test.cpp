// The timing of a joint path: the minimum-jerk profile against finite differences and
// its closed-form peaks, rows on the path and at rest at every vertex, derivatives that
// agree with the positions, and limits kept (by the file check of verify/).
#include <random>

#include <gtest/gtest.h>

#include "modsynth/plan/time_scaling.hpp"
#include "modsynth/verify/motion_check.hpp"
#include "test_support.hpp"

namespace modsynth::plan {
namespace {

TEST(MinimumJerk, DerivativesMatchFiniteDifferencesAndPeaksAreTheClosedForm) {
  const double h = 1e-6;
  double peak_rate = 0.0, peak_curvature = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double tau = i / 1000.0;
    if (i > 0 && i < 1000) {
      EXPECT_NEAR(minimumJerkRate(tau), (minimumJerk(tau + h) - minimumJerk(tau - h)) / (2 * h), 1e-7);
      EXPECT_NEAR(minimumJerkCurvature(tau), (minimumJerkRate(tau + h) - minimumJerkRate(tau - h)) / (2 * h), 1e-6);
    }
    peak_rate = std::max(peak_rate, minimumJerkRate(tau));
    peak_curvature = std::max(peak_curvature, std::abs(minimumJerkCurvature(tau)));
  }
  EXPECT_DOUBLE_EQ(minimumJerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimumJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(minimumJerkRate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimumJerkRate(1.0), 0.0);
  EXPECT_DOUBLE_EQ(minimumJerkCurvature(0.0), 0.0);
  EXPECT_NEAR(minimumJerkCurvature(1.0), 0.0, 1e-12);
  EXPECT_NEAR(peak_rate, 1.875, 1e-12);                    // at tau = 1/2
  EXPECT_NEAR(peak_curvature, 10.0 / std::sqrt(3.0), 1e-4);  // at tau = 1/2 -+ sqrt(3)/6
}

TEST(TimePath, OneJointTakesTheClosedFormTime) {
  JointLimits limits{Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd::Constant(1, 4.0)};
  // Speed-bound: 1.875 * 3 / 2 = 2.8125 s beats sqrt(5.7735 * 3 / 4) = 2.08 s.
  auto timed = timePath({Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 3.0)}, limits);
  EXPECT_NEAR(timed.duration(), 1.875 * 3.0 / (2.0 * kLimitMargin), 1e-12);
  // Acceleration-bound: a short move.
  timed = timePath({Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.1)}, limits);
  EXPECT_NEAR(timed.duration(), std::sqrt(10.0 / std::sqrt(3.0) * 0.1 / (4.0 * kLimitMargin)), 1e-12);
}

TEST(TimePath, RowsStayOnThePathAndAtRestAtEveryVertex) {
  std::mt19937 rng(31);
  const int n = 4;
  std::vector<Eigen::VectorXd> vertices;
  for (int k = 0; k < 6; ++k)
    vertices.push_back(testing::uniformIn(rng, Eigen::VectorXd::Constant(n, -2), Eigen::VectorXd::Constant(n, 2)));
  vertices.push_back(vertices.back());  // a repeated vertex is one stop
  JointLimits limits{Eigen::Vector4d(1.466, 3.351, 1.0, 9.4), Eigen::Vector4d(5, 10, 2, 20)};
  const TimedPath timed = timePath(vertices, limits, 0.02);
  ASSERT_EQ(timed.vertex_row.size(), vertices.size());
  EXPECT_EQ(timed.vertex_row[6], timed.vertex_row[5]);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const int r = timed.vertex_row[k];
    EXPECT_EQ(timed.q[r], vertices[k]);  // exactly the vertex
    EXPECT_TRUE(timed.qd[r].isZero());
    EXPECT_TRUE(timed.qdd[r].isZero());
  }
  for (std::size_t r = 1; r < timed.t.size(); ++r) {
    EXPECT_GT(timed.t[r], timed.t[r - 1]);
    EXPECT_LE(timed.t[r] - timed.t[r - 1], 0.02 + 1e-12);
  }
  // Each row between vertices k-1 and k lies on their segment.
  for (std::size_t k = 1; k < vertices.size(); ++k) {
    const Eigen::VectorXd d = vertices[k] - vertices[k - 1];
    if (d.isZero()) continue;
    for (int r = timed.vertex_row[k - 1]; r <= timed.vertex_row[k]; ++r) {
      const Eigen::VectorXd e = timed.q[r] - vertices[k - 1];
      const double s = e.dot(d) / d.squaredNorm();
      EXPECT_GE(s, -1e-12);
      EXPECT_LE(s, 1.0 + 1e-12);
      EXPECT_LT((e - s * d).norm(), 1e-12);
    }
  }
  // Velocities and accelerations agree with central differences of the positions.
  for (std::size_t r = 1; r + 1 < timed.t.size(); ++r) {
    const double h0 = timed.t[r] - timed.t[r - 1], h1 = timed.t[r + 1] - timed.t[r];
    if (std::abs(h0 - h1) > 1e-9) continue;  // only inside a piece, at equal spacing
    const Eigen::VectorXd v = (timed.q[r + 1] - timed.q[r - 1]) / (h0 + h1);
    const Eigen::VectorXd a = (timed.q[r + 1] - 2 * timed.q[r] + timed.q[r - 1]) / (h0 * h1);
    EXPECT_LT((v - timed.qd[r]).cwiseQuotient(limits.speed).cwiseAbs().maxCoeff(), 0.02) << r;
    EXPECT_LT((a - timed.qdd[r]).cwiseQuotient(limits.acceleration).cwiseAbs().maxCoeff(), 0.05) << r;
  }
  // The file check finds every limit kept, and one of them binding.
  const verify::MotionVerdict v =
      verify::checkMotion(timed.t, timed.q, timed.qd, timed.qdd, limits.speed, limits.acceleration);
  EXPECT_TRUE(v.ok) << v.why;
  EXPECT_LE(v.max_speed_ratio, 1.0);
  EXPECT_LE(v.max_acceleration_ratio, 1.0);
  EXPECT_GT(std::max(v.max_speed_ratio, v.max_acceleration_ratio), 0.99);
}

}  // namespace
}  // namespace modsynth::plan
