// Distances against dense sampling of the segments (an independent brute force), and
// their gradients against central finite differences.
#include "modsynth/geometry/distance.hpp"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace modsynth::geometry {
namespace {

Eigen::Vector3d randomPoint(std::mt19937& rng, double s = 1.0) {
  std::uniform_real_distribution<double> u(-s, s);
  return {u(rng), u(rng), u(rng)};
}

constexpr int kSamples = 4000;

TEST(Distance, SegmentPointMatchesSampling) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = randomPoint(rng), b = randomPoint(rng), c = randomPoint(rng);
    double best = 1e9;
    for (int i = 0; i <= kSamples; ++i) best = std::min(best, (a + (b - a) * i / double(kSamples) - c).norm());
    EXPECT_NEAR(segmentPoint(a, b, c).distance, best, 1e-3 * (b - a).norm() + 1e-12);
    EXPECT_LE(segmentPoint(a, b, c).distance, best + 1e-12);
  }
}

TEST(Distance, SegmentSegmentMatchesSampling) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d a1 = randomPoint(rng), b1 = randomPoint(rng), a2 = randomPoint(rng), b2 = randomPoint(rng);
    double best = 1e9;
    for (int i = 0; i <= 300; ++i)
      for (int j = 0; j <= 300; ++j)
        best = std::min(best, ((a1 + (b1 - a1) * i / 300.0) - (a2 + (b2 - a2) * j / 300.0)).norm());
    const double d = segmentSegment(a1, b1, a2, b2).distance;
    EXPECT_LE(d, best + 1e-12);
    EXPECT_NEAR(d, best, 2e-2);
  }
  // Parallel and degenerate segments.
  EXPECT_NEAR(segmentSegment({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {2, 1, 0}).distance, 1.0, 1e-12);
  EXPECT_NEAR(segmentSegment({0, 0, 0}, {0, 0, 0}, {0, 2, 0}, {0, 2, 0}).distance, 2.0, 1e-12);
}

// The seeder skips the exact distance of a pair whose bounding boxes' gap already
// clears: the gap must never exceed the distance, and is the distance for points and
// for segments separated along an axis.
double segmentBoxGap(const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, const Eigen::Vector3d& a2,
                     const Eigen::Vector3d& b2) {
  return std::sqrt(boxGapSquared(a1.cwiseMin(b1), a1.cwiseMax(b1), a2.cwiseMin(b2), a2.cwiseMax(b2)));
}

TEST(Distance, BoxGapIsALowerBoundOfTheSegmentDistance) {
  std::mt19937 rng(3);
  int apart = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double s = trial % 2 ? 0.3 : 1.0;  // short segments are often apart
    const Eigen::Vector3d a1 = randomPoint(rng, s), b1 = a1 + randomPoint(rng, s);
    const Eigen::Vector3d a2 = randomPoint(rng), b2 = a2 + randomPoint(rng, s);
    const double gap = segmentBoxGap(a1, b1, a2, b2);
    EXPECT_GE(gap, 0.0);
    EXPECT_LE(gap, segmentSegment(a1, b1, a2, b2).distance + 1e-12);
    apart += gap > 0.0;
  }
  EXPECT_GT(apart, 200) << "too few separated pairs to test the bound";
  const Eigen::Vector3d p(0.1, -0.2, 0.3), c(-0.4, 0.5, 0.9);
  EXPECT_NEAR(segmentBoxGap(p, p, c, c), (p - c).norm(), 1e-15);
  EXPECT_NEAR(segmentBoxGap({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {2, 1, 0}), 1.0, 1e-15);
  EXPECT_EQ(segmentBoxGap({0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0, 1, 1}), 0.0);  // crossing
}

TEST(Distance, SegmentBoxMatchesSamplingOfPointDistances) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = randomPoint(rng), b = randomPoint(rng), center = randomPoint(rng, 0.3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(trial * 0.37, randomPoint(rng).normalized()).toRotationMatrix();
    const Eigen::Vector3d half(0.2, 0.3, 0.1);
    double best = 1e9;
    for (int i = 0; i <= kSamples; ++i) {
      const Eigen::Vector3d p = R.transpose() * (a + (b - a) * i / double(kSamples) - center);
      best = std::min(best, pointBoxSigned(p, half, nullptr));
    }
    const double d = segmentBox(a, b, center, R, half).distance;
    EXPECT_LE(d, best + 1e-12);  // exact: never above a sample
    EXPECT_NEAR(d, best, 1e-3);
  }
}

// Segments beside, above and across a box, parallel to its faces or not: the ones that
// stay outside are solved from fewer candidates than the ones that enter.
TEST(Distance, SegmentBoxOutsideAndAcrossMatchSampling) {
  const Eigen::Vector3d half(0.2, 0.3, 0.1);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector3d a = randomPoint(rng) * 0.6, b = randomPoint(rng) * 0.6;
    // Every fourth segment parallel to the top face, just above it.
    const Eigen::Vector3d lift(0.0, 0.0, trial % 4 == 0 ? 0.1 + 0.01 * (trial % 7) - a.z() : 0.0);
    const Eigen::Vector3d a2 = a + lift, b2 = trial % 4 == 0 ? Eigen::Vector3d(b.x(), b.y(), a2.z()) : b;
    double best = 1e9;
    for (int i = 0; i <= kSamples; ++i)
      best = std::min(best, pointBoxSigned(a2 + (b2 - a2) * i / double(kSamples), half, nullptr));
    const double d = segmentBox(a2, b2, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), half).distance;
    EXPECT_LE(d, best + 1e-12) << trial;
    EXPECT_NEAR(d, best, 1e-3) << trial;
  }
}

TEST(Distance, PointBoxSignedIsExactOnAxesAndCorners) {
  const Eigen::Vector3d half(1, 2, 3);
  EXPECT_DOUBLE_EQ(pointBoxSigned({2, 0, 0}, half, nullptr), 1.0);
  EXPECT_DOUBLE_EQ(pointBoxSigned({0, 0, 0}, half, nullptr), -1.0);
  EXPECT_DOUBLE_EQ(pointBoxSigned({0, 1.5, 0}, half, nullptr), -0.5);
  EXPECT_NEAR(pointBoxSigned({4, 6, 3}, half, nullptr), 5.0, 1e-15);  // corner: (3, 4, 0)
}

template <class F>
void checkEndpointGradient(F f, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& ga,
                           const Eigen::Vector3d& gb) {
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
    EXPECT_NEAR((f(a + e, b) - f(a - e, b)) / (2 * h), ga[i], 1e-5);
    EXPECT_NEAR((f(a, b + e) - f(a, b - e)) / (2 * h), gb[i], 1e-5);
  }
}

TEST(Distance, GradientsMatchFiniteDifferences) {
  std::mt19937 rng(4);
  const Eigen::Vector3d half(0.2, 0.3, 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d a = randomPoint(rng), b = randomPoint(rng), c = randomPoint(rng);
    const Eigen::Vector3d a2 = randomPoint(rng), b2 = randomPoint(rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3 * trial, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const auto sp = segmentPoint(a, b, c);
    checkEndpointGradient([&](auto x, auto y) { return segmentPoint(x, y, c).distance; }, a, b, sp.d_a, sp.d_b);
    const auto ss = segmentSegment(a, b, a2, b2);
    checkEndpointGradient([&](auto x, auto y) { return segmentSegment(x, y, a2, b2).distance; }, a, b, ss.d_a1,
                          ss.d_b1);
    checkEndpointGradient([&](auto x, auto y) { return segmentSegment(a, b, x, y).distance; }, a2, b2, ss.d_a2,
                          ss.d_b2);
    // Outside the box the signed distance is smooth; inside it is a max of planes
    // (checked below), where the gradient is a subgradient and differences disagree.
    const auto sb = segmentBox(a, b, c * 0.3, R, half);
    if (sb.distance > 1e-3) {
      checkEndpointGradient([&](auto x, auto y) { return segmentBox(x, y, c * 0.3, R, half).distance; }, a, b,
                            sb.d_a, sb.d_b);
    }
    const auto sg = segmentGround(a, b, -0.5);
    checkEndpointGradient([&](auto x, auto y) { return segmentGround(x, y, -0.5).distance; }, a, b, sg.d_a, sg.d_b);
    // A half-space of any normal: the ground is the one of normal z.
    const Eigen::Vector3d n = (c + Eigen::Vector3d(0.1, -0.2, 0.3)).normalized();
    const auto sh = segmentPlane(a, b, n, 0.2);
    checkEndpointGradient([&](auto x, auto y) { return segmentPlane(x, y, n, 0.2).distance; }, a, b, sh.d_a, sh.d_b);
    EXPECT_NEAR(sh.distance, std::min(n.dot(a), n.dot(b)) - 0.2, 1e-12);
    EXPECT_EQ(segmentPlane(a, b, Eigen::Vector3d::UnitZ(), -0.5).distance, sg.distance);
  }
}

TEST(Distance, PenetratingSegmentHasNegativeDistanceAndOutwardGradient) {
  const Eigen::Vector3d half(0.2, 0.3, 0.1);
  // Through the box along x at y = 0.1: deepest point 0.1 from the +z face, 0.2 from +y.
  const auto d = segmentBox({-1, 0.1, 0.0}, {1, 0.1, 0.0}, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), half);
  EXPECT_NEAR(d.distance, -0.1, 1e-9);
  EXPECT_NEAR((d.d_a + d.d_b).norm(), 1.0, 1e-9);  // pushing both ends along the normal
  EXPECT_NEAR(std::abs((d.d_a + d.d_b).z()), 1.0, 1e-9);
}

}  // namespace
}  // namespace modsynth::geometry
