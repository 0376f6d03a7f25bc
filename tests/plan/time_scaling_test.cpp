// The time-optimal timing of a joint path against closed forms (a trapezoid under speed
// and acceleration limits, bang-bang under a torque limit), rows on the path and at rest
// at every vertex, rows that are exact samples of a motion of constant acceleration
// between them, limits kept (by the file check of verify/), and a piece whose static
// torque is over its limit reported.
#include <random>

#include <gtest/gtest.h>

#include "modsynth/plan/time_scaling.hpp"
#include "modsynth/verify/motion_check.hpp"
#include "test_support.hpp"

namespace modsynth::plan {
namespace {

std::vector<Eigen::VectorXd> oneJoint(double from, double to) {
  return {Eigen::VectorXd::Constant(1, from), Eigen::VectorXd::Constant(1, to)};
}

TEST(TimePath, OneJointTakesTheClosedFormTime) {
  const JointLimits limits{Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd::Constant(1, 4.0), {}};
  const double V = kLimitMargin * 2.0, A = kLimitMargin * 4.0;
  // A trapezoid: 3 rad at up to 2 rad/s, accelerating at 4 rad/s^2.
  EXPECT_NEAR(timePath(oneJoint(0.0, 3.0), limits).duration(), 3.0 / V + V / A, 2e-3);
  // Too short to reach the speed: bang-bang.
  EXPECT_NEAR(timePath(oneJoint(0.0, 0.1), limits).duration(), 2.0 * std::sqrt(0.1 / A), 2e-3);
}

TEST(TimePath, AMotionOfTooManyRowsIsRefusedBeforeAnyRowIsMade) {
  // 3 rad at 0.01 rad/s: about 300 s, 15,000 rows at 0.02 s.
  const JointLimits slow{Eigen::VectorXd::Constant(1, 0.01), Eigen::VectorXd::Constant(1, 4.0), {}};
  double e_seconds = 0.0;
  try {
    (void)timePath(oneJoint(0.0, 3.0), slow, nullptr, 0.02, 1000);
    ADD_FAILURE() << "expected MotionTooLong";
  } catch (const MotionTooLong& e) {
    e_seconds = e.seconds;
    EXPECT_NEAR(e.seconds, 3.0 / (kLimitMargin * 0.01), 3.0);  // the grid's first and last intervals: +2 s
    EXPECT_GT(e.rows, 14000.0);
  }
  const TimedPath ok = timePath(oneJoint(0.0, 3.0), slow, nullptr, 0.02, 20000);  // within the limit: the same motion
  EXPECT_DOUBLE_EQ(ok.duration(), e_seconds);
  EXPECT_LE(ok.t.size(), 20000u);
}

TEST(TimePath, ATorqueLimitedJointTakesTheBangBangTime) {
  // A joint about a vertical axis: tau = I ddq; torque, not acceleration, binds.
  const double I = 0.2, T = 1.5;
  const JointLimits limits{Eigen::VectorXd::Constant(1, 50.0), Eigen::VectorXd::Constant(1, 100.0),
                           Eigen::VectorXd::Constant(1, T)};
  const TorqueModel torque = [&](const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& ddq) {
    return Eigen::VectorXd(I * ddq);
  };
  const TimedPath timed = timePath(oneJoint(0.0, 1.2), limits, torque);
  EXPECT_TRUE(timed.torque_infeasible.empty());
  EXPECT_NEAR(timed.duration(), 2.0 * std::sqrt(1.2 * I / (kTorqueMargin * T)), 1e-3);
  // Without the torque model the acceleration limit binds: far faster.
  EXPECT_LT(timePath(oneJoint(0.0, 1.2), limits).duration(), 0.5 * timed.duration());
}

// A pendulum, tau = I ddq + m g l sin(q): every row (and between rows) within the
// torque limit. With a limit below m g l it still swings through the horizontal (its
// speed carries it), but it cannot come to rest there.
TEST(TimePath, APendulumHoldsItsTorqueOrSaysItCannot) {
  const double I = 0.3, mgl = 6.0;
  const TorqueModel torque = [&](const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd& ddq) {
    return Eigen::VectorXd(I * ddq + mgl * q.array().sin().matrix());
  };
  JointLimits limits{Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 50.0),
                     Eigen::VectorXd::Constant(1, 7.0)};
  verify::MotionLimits check{limits.speed, limits.acceleration, {}, {}, limits.torque, torque};
  for (const double limit : {7.0, 5.0}) {
    limits.torque[0] = check.torque[0] = limit;
    const TimedPath timed = timePath(oneJoint(-0.5, 2.5), limits, torque);
    EXPECT_TRUE(timed.torque_infeasible.empty()) << limit;
    const verify::MotionVerdict v = verify::checkMotion(timed.t, timed.q, timed.qd, timed.qdd, check);
    EXPECT_TRUE(v.ok) << limit << ": " << v.why;
    EXPECT_GT(v.max_torque_ratio, 0.97) << limit;  // time-optimal: the torque binds
  }
  const TimedPath over = timePath(oneJoint(-0.5, M_PI / 2), limits, torque);  // to rest at the horizontal
  ASSERT_EQ(over.torque_infeasible, std::vector<int>{0});
  const verify::MotionVerdict v = verify::checkMotion(over.t, over.q, over.qd, over.qdd, check);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.why.find("at rest"), std::string::npos) << v.why;
}

// Two vertices an ulp apart (two IK solutions of one pose) would make a piece of
// nanoseconds, whose rows the file's 9-decimal times cannot tell apart: one stop.
TEST(TimePath, VerticesWithinANanoradianAreOneStop) {
  Eigen::VectorXd a(2), b(2);
  a << 1.5433235961759808, -1.5892681568578786;
  b = a;
  b[0] += 1e-15, b[1] -= 4e-12;
  const JointLimits limits{Eigen::Vector2d(1, 1), Eigen::Vector2d(20, 20), {}};
  const TimedPath timed = timePath({a, b, Eigen::Vector2d(0.5, 0.5)}, limits);
  ASSERT_EQ(timed.vertex_row.size(), 3u);
  EXPECT_EQ(timed.vertex_row[1], timed.vertex_row[0]);
  EXPECT_GT(timed.vertex_row[2], 0);
  const verify::MotionVerdict v = verify::checkMotion(timed.t, timed.q, timed.qd, timed.qdd,
                                                      {limits.speed, limits.acceleration, {}, {}, {}, nullptr});
  EXPECT_TRUE(v.ok) << v.why;
}

TEST(TimePath, RowsStayOnThePathAndAtRestAtEveryVertex) {
  std::mt19937 rng(31);
  const int n = 4;
  std::vector<Eigen::VectorXd> vertices;
  for (int k = 0; k < 6; ++k)
    vertices.push_back(testing::uniformIn(rng, Eigen::VectorXd::Constant(n, -2), Eigen::VectorXd::Constant(n, 2)));
  vertices.push_back(vertices.back());  // a repeated vertex is one stop
  const JointLimits limits{Eigen::Vector4d(1.466, 3.351, 1.0, 9.4), Eigen::Vector4d(5, 10, 2, 20), {}};
  const TimedPath timed = timePath(vertices, limits, nullptr, 0.02);
  ASSERT_EQ(timed.vertex_row.size(), vertices.size());
  EXPECT_EQ(timed.vertex_row[6], timed.vertex_row[5]);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const int r = timed.vertex_row[k];
    EXPECT_EQ(timed.q[r], vertices[k]);  // exactly the vertex
    EXPECT_TRUE(timed.qd[r].isZero());
  }
  EXPECT_TRUE(timed.qdd.back().isZero());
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
  // From each row to the next the joints move at the row's acceleration, exactly.
  for (std::size_t r = 0; r + 1 < timed.t.size(); ++r) {
    const double h = timed.t[r + 1] - timed.t[r];
    EXPECT_LT((timed.q[r] + h * timed.qd[r] + 0.5 * h * h * timed.qdd[r] - timed.q[r + 1]).norm(), 1e-9) << r;
    EXPECT_LT((timed.qd[r] + h * timed.qdd[r] - timed.qd[r + 1]).norm(), 1e-7) << r;
  }
  // The file check finds every limit kept, and one of them binding.
  const verify::MotionVerdict v = verify::checkMotion(timed.t, timed.q, timed.qd, timed.qdd,
                                                      {limits.speed, limits.acceleration, {}, {}, {}, nullptr});
  EXPECT_TRUE(v.ok) << v.why;
  EXPECT_LE(v.max_speed_ratio, 1.0);
  EXPECT_LE(v.max_acceleration_ratio, 1.0);
  EXPECT_GT(std::max(v.max_speed_ratio, v.max_acceleration_ratio), 0.99);
}

}  // namespace
}  // namespace modsynth::plan
