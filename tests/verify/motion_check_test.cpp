// The file check of a timed trajectory: the cubic between rows against a polynomial it
// must reproduce, and each kind of violation found, including one only between rows
// and a torque over its limit.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "modsynth/verify/motion_check.hpp"

namespace modsynth::verify {
namespace {

TEST(CubicHermite, ReproducesAnyCubic) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    double c[4];
    for (double& x : c) x = u(rng);
    auto p = [&](double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); };
    auto v = [&](double t) { return c[1] + t * (2 * c[2] + t * 3 * c[3]); };
    auto a = [&](double t) { return 2 * c[2] + t * 6 * c[3]; };
    const double t0 = u(rng), h = 0.05 + std::abs(u(rng));
    for (double s : {0.0, 0.2 * h, 0.5 * h, 0.9 * h, h}) {
      const Eigen::Vector3d m = cubicHermite(p(t0), v(t0), p(t0 + h), v(t0 + h), h, s);
      EXPECT_NEAR(m[0], p(t0 + s), 1e-9);
      EXPECT_NEAR(m[1], v(t0 + s), 1e-8);
      EXPECT_NEAR(m[2], a(t0 + s), 1e-6);
    }
  }
}

struct Rows {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd;
  void add(double time, double pos, double vel, double acc) {
    t.push_back(time);
    q.push_back(Eigen::VectorXd::Constant(1, pos));
    qd.push_back(Eigen::VectorXd::Constant(1, vel));
    qdd.push_back(Eigen::VectorXd::Constant(1, acc));
  }
  MotionVerdict check(MotionLimits limits = {}) const {
    limits.speed = Eigen::VectorXd::Constant(1, 1.0);
    limits.acceleration = Eigen::VectorXd::Constant(1, 2.0);
    return checkMotion(t, q, qd, qdd, limits);
  }
};

TEST(CheckMotion, FindsEachViolation) {
  Rows slow;  // 0.1 rad in 1 s, at rest at both ends: fine
  slow.add(0.0, 0.0, 0.0, 0.0);
  slow.add(1.0, 0.1, 0.0, 0.0);
  EXPECT_TRUE(slow.check().ok) << slow.check().why;

  Rows jump = slow;  // both rows within limits, but 1 rad in 0.5 s between them
  jump.t[1] = 0.5;
  jump.q[1][0] = 1.0;
  const MotionVerdict between = jump.check();
  EXPECT_FALSE(between.ok);
  EXPECT_NEAR(between.max_speed_ratio, 1.5 / 0.5, 1e-3);  // the cubic's peak

  Rows moving = slow;  // ends with a velocity
  moving.qd[1][0] = 0.2;
  EXPECT_NE(moving.check().why.find("not at rest"), std::string::npos);

  Rows backwards = slow;
  backwards.add(0.5, 0.1, 0.0, 0.0);
  EXPECT_NE(backwards.check().why.find("time does not increase"), std::string::npos);

  Rows fast;  // a row over the speed limit
  fast.add(0.0, 0.0, 0.0, 0.0);
  fast.add(1.0, 0.5, 1.5, 0.0);
  fast.add(2.0, 1.0, 0.0, 0.0);
  EXPECT_FALSE(fast.check().ok);
  EXPECT_GE(fast.check().max_speed_ratio, 1.5);
}

// A pendulum, tau = I ddq + m g l sin(q), through the horizontal (q = pi / 2) between two
// rows: its torque limit holds at both rows and fails only between them.
TEST(CheckMotion, FindsATorqueOverItsLimitBetweenRows) {
  const double I = 0.5, mgl = 10.0;
  Rows swing;
  swing.add(0.0, 0.2, 0.0, 0.0);
  swing.add(6.0, M_PI - 0.2, 0.0, 0.0);
  MotionLimits limits;
  limits.torque = Eigen::VectorXd::Constant(1, 9.0);
  limits.torques = [&](const Eigen::VectorXd& q, const Eigen::VectorXd&, const Eigen::VectorXd& ddq) {
    return Eigen::VectorXd(I * ddq + mgl * q.array().sin().matrix());
  };
  const MotionVerdict v = swing.check(limits);
  EXPECT_FALSE(v.ok);
  EXPECT_GT(v.max_torque_ratio, 10.0 / 9.0 * 0.99);
  EXPECT_EQ(v.max_torque_joint, 0);
  EXPECT_NEAR(v.max_torque_time, 3.0, 0.03);
  EXPECT_NE(v.why.find("joint_1 needs"), std::string::npos) << v.why;
  limits.torque[0] = 12.0;
  EXPECT_TRUE(swing.check(limits).ok) << swing.check(limits).why;
}

TEST(CheckMotion, FindsAPositionOutsideTheLimitsAtOrBetweenRows) {
  Rows back;  // arrives at 0.5 moving backwards: the cubic passes above 0.5 before it
  back.add(0.0, 0.0, 0.0, 0.0);
  back.add(1.0, 0.5, -1.0, 0.0);
  back.add(2.0, 0.0, 0.0, 0.0);
  auto check = [&](double lower, double upper) {
    MotionLimits limits{Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Constant(1, 100.0),
                        Eigen::VectorXd::Constant(1, lower), Eigen::VectorXd::Constant(1, upper), {}, nullptr};
    return checkMotion(back.t, back.q, back.qd, back.qdd, limits);
  };
  // The peak of p(x) = 2.5x^2 - 2x^3 on [0, 1] (p(1) = 0.5, p'(1) = -1; h = 1).
  double peak = 0.0;
  for (int i = 0; i <= kSamplesBetweenRows; ++i) {
    const double x = double(i) / kSamplesBetweenRows;
    peak = std::max(peak, x * x * (2.5 - 2.0 * x));
  }
  ASSERT_GT(peak, 0.55);
  EXPECT_TRUE(check(-1.0, 1.0).ok) << check(-1.0, 1.0).why;
  const MotionVerdict between = check(-1.0, 0.55);  // every row inside, the motion not
  EXPECT_FALSE(between.ok);
  EXPECT_NEAR(between.max_limit_excess, peak - 0.55, 1e-9);
  EXPECT_NE(between.why.find("passes its position limits"), std::string::npos) << between.why;
  const MotionVerdict at_row = check(0.1, 1.0);  // the first and last rows lie below the limit
  EXPECT_FALSE(at_row.ok);
  EXPECT_NEAR(at_row.max_limit_excess, 0.1, 1e-12);
}

}  // namespace
}  // namespace modsynth::verify
