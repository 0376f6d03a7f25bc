// The position rows' polytope (constraints::positionDirection): every direction gets at
// least the slab distance, and its farthest corner, found by solving every triple of
// its faces, is where kPositionInscribed says.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "modsynth/constraints/waypoint_model.hpp"

namespace modsynth::constraints {
namespace {

TEST(PositionPolytope, DirectionsAreUnitAndPairwiseNotParallel) {
  for (int i = 0; i < kPositionSlabs; ++i) {
    EXPECT_NEAR(positionDirection(i).norm(), 1.0, 1e-15);
    for (int j = 0; j < i; ++j) EXPECT_LT(std::abs(positionDirection(i).dot(positionDirection(j))), 1.0 - 1e-6);
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(positionDirection(i), Eigen::Vector3d::Unit(i));  // the axes first
}

TEST(PositionPolytope, FarthestCornerIsTheStatedRatioOutside) {
  // Corners of {p : |n_k . p| <= 1}: points where three faces meet and no face is crossed.
  double farthest = 0.0;
  int corners = 0;
  const int faces = 2 * kPositionSlabs;
  auto face = [](int f, double* side) {
    *side = f % 2 ? -1.0 : 1.0;
    return positionDirection(f / 2);
  };
  for (int a = 0; a < faces; ++a)
    for (int b = a + 1; b < faces; ++b)
      for (int c = b + 1; c < faces; ++c) {
        Eigen::Matrix3d M;
        Eigen::Vector3d rhs;
        M.row(0) = face(a, &rhs[0]).transpose();
        M.row(1) = face(b, &rhs[1]).transpose();
        M.row(2) = face(c, &rhs[2]).transpose();
        if (std::abs(M.determinant()) < 1e-9) continue;
        const Eigen::Vector3d p = M.partialPivLu().solve(rhs);
        bool inside = true;
        for (int k = 0; k < kPositionSlabs && inside; ++k) inside = std::abs(positionDirection(k).dot(p)) <= 1.0 + 1e-9;
        if (!inside) continue;
        ++corners;
        farthest = std::max(farthest, p.norm());
      }
  ASSERT_GT(corners, 0);
  // Inside the ball of 1 / kPositionInscribed, and the constant no looser than 1e-4.
  EXPECT_LE(farthest, 1.0 / kPositionInscribed);
  EXPECT_GT(farthest, 1.0 / (kPositionInscribed + 1e-4));
  // With the default margin the corners stay inside the stated tolerance, and every
  // direction gets more than a box with the same corners (1 / sqrt 3 of them).
  const double slab = Margins{}.position * kPositionInscribed;
  EXPECT_LE(slab * farthest, Margins{}.position);
  EXPECT_LT(Margins{}.position, 1.0);
  EXPECT_GT(slab, 0.72);
  EXPECT_GT(slab, 1.0 / std::sqrt(3.0) * Margins{}.position);
}

}  // namespace
}  // namespace modsynth::constraints
