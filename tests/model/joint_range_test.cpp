// Joint ranges: the search range of a limited joint, the hinge the seeder puts on it
// (against a closed form and a central difference) and the turn of an angle inside it.
#include "modsynth/model/joint_range.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace modsynth::model {
namespace {

TEST(JointRange, AJointWithoutLimitsKeepsTwoTurns) {
  const Range none = unlimitedJointRange();
  EXPECT_FALSE(isLimited(none));
  EXPECT_EQ(searchRange(none).min, -2.0 * M_PI);
  EXPECT_EQ(searchRange(none).max, 2.0 * M_PI);
  // A start draws from one turn, as before limits existed.
  EXPECT_EQ(drawRange(none).min, -M_PI);
  EXPECT_EQ(drawRange(none).max, M_PI);
  for (const double q : {-20.0, -3.0, 0.0, 5.0, 40.0}) EXPECT_EQ(turnViolation(q, searchRange(none)), 0.0);
}

TEST(JointRange, ALimitedJointIsSearchedInsideItsLimitsByTheMargin) {
  const Range limits{-1.0, 2.0};
  ASSERT_TRUE(isLimited(limits));
  EXPECT_DOUBLE_EQ(searchRange(limits).min, -1.0 + kJointLimitMargin);
  EXPECT_DOUBLE_EQ(searchRange(limits).max, 2.0 - kJointLimitMargin);
  EXPECT_DOUBLE_EQ(drawRange(limits).min, -1.0 + kJointLimitMargin);
  EXPECT_DOUBLE_EQ(drawRange(limits).max, 2.0 - kJointLimitMargin);
  // Limits outside one turn: a start draws from the search range itself.
  EXPECT_DOUBLE_EQ(drawRange({4.0, 5.0}).min, 4.0 + kJointLimitMargin);
}

TEST(JointRange, TheViolationIsTheDistanceToTheNearestTurnOfTheRange) {
  const Range r{-0.5, 1.0};  // width 1.5; the gap between turns is 2 pi - 1.5
  EXPECT_EQ(turnViolation(0.2, r), 0.0);
  EXPECT_EQ(turnViolation(0.2 + 2.0 * M_PI, r), 0.0);
  EXPECT_NEAR(turnViolation(1.3, r), 0.3, 1e-12);                  // past the upper end
  EXPECT_NEAR(turnViolation(-0.9, r), -0.4, 1e-12);                // before the lower end
  EXPECT_NEAR(turnViolation(1.3 - 4.0 * M_PI, r), 0.3, 1e-12);     // two turns down
  EXPECT_NEAR(turnViolation(2.0 * M_PI - 0.6, r), -0.1, 1e-12);    // nearer the next turn's lower end
  // A range of a whole turn holds every angle.
  EXPECT_EQ(turnViolation(3.0, {-3.2, 3.2}), 0.0);
}

TEST(JointRange, TheViolationHasSlopeOneOutsideTheRange) {
  const Range r{-0.5, 1.0};
  const double h = 1e-6;
  for (int k = -2; k <= 2; ++k)
    for (const double q : {r.max + 0.2, r.max + 1.5, r.min - 0.2, r.min - 1.5}) {
      const double at = q + 2.0 * M_PI * k;
      ASSERT_NE(turnViolation(at, r), 0.0);
      EXPECT_NEAR((turnViolation(at + h, r) - turnViolation(at - h, r)) / (2.0 * h), 1.0, 1e-6) << "q = " << at;
    }
}

TEST(JointRange, AnAngleIsMovedToItsTurnInsideTheRangeNearestTheGivenAngle) {
  const Range wide{-6.0, 6.0};
  // Two turns of 0.5 lie inside: 0.5 and 0.5 - 2 pi.
  EXPECT_NEAR(inRangeNear(0.5, wide, 0.0), 0.5, 1e-12);
  EXPECT_NEAR(inRangeNear(0.5, wide, -5.0), 0.5 - 2.0 * M_PI, 1e-12);
  EXPECT_NEAR(inRangeNear(0.5 + 4.0 * M_PI, wide, 1.0), 0.5, 1e-12);
  // No turn inside: the nearer end.
  const Range narrow{-0.5, 1.0};
  EXPECT_EQ(inRangeNear(1.3, narrow, 0.0), 1.0);
  EXPECT_EQ(inRangeNear(-0.9 + 2.0 * M_PI, narrow, 0.0), -0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 100; ++i) {
    const double q = u(rng), v = inRangeNear(q, narrow, 0.3);
    EXPECT_TRUE(narrow.contains(v));
    if (turnViolation(q, narrow) == 0.0) {
      EXPECT_NEAR(std::remainder(v - q, 2.0 * M_PI), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace modsynth::model
