// A motion sampled at a CoBRA task's time step: every stop on a sample, every sample on
// the motion slowed down (the closed form of a bang-bang move), velocities and
// accelerations scaled by the slowing, and the solution's fields as Timor reads them.
#include "modsynth/results/cobra_solution.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace modsynth::results {
namespace {

Eigen::VectorXd v1(double x) { return Eigen::VectorXd::Constant(1, x); }

// 0 -> 1 at +-2 rad/s^2 (rest to rest in 2 / sqrt(2) s), a stop, then 1 -> 1.5 the same way.
TrajectoryRows twoMoves(double* first_duration) {
  const double a = 2.0, T1 = 2.0 * std::sqrt(1.0 / a), T2 = 2.0 * std::sqrt(0.5 / a);
  *first_duration = T1;
  TrajectoryRows r;
  auto row = [&](double t, double q, double qd, double qdd) {
    r.t.push_back(t), r.q.push_back(v1(q)), r.qd.push_back(v1(qd)), r.qdd.push_back(v1(qdd));
  };
  row(0, 0, 0, a);
  row(T1 / 2, 0.5, a * T1 / 2, -a);
  row(T1, 1, 0, a);
  row(T1 + T2 / 2, 1.25, a * T2 / 2, -a);
  row(T1 + T2, 1.5, 0, 0);
  return r;
}

TEST(SampleAtStep, StopsFallOnSamplesAndSamplesLieOnTheSlowedMotion) {
  double T1 = 0.0;
  const TrajectoryRows rows = twoMoves(&T1);
  const double step = 0.1;
  std::vector<int> at;
  const TrajectoryRows s = sampleAtStep(rows, {0, 2, 2, 4}, step, &at);
  ASSERT_EQ(at.size(), 4u);
  const int n1 = static_cast<int>(std::ceil(T1 / step));
  EXPECT_EQ(at[0], 0);
  EXPECT_EQ(at[1], n1);
  EXPECT_EQ(at[2], n1);  // two goals on one row: one sample
  EXPECT_EQ(at[3], static_cast<int>(s.t.size()) - 1);
  for (std::size_t i = 0; i < s.t.size(); ++i) EXPECT_DOUBLE_EQ(s.t[i], i * step);
  EXPECT_DOUBLE_EQ(s.q[at[1]][0], 1.0);
  EXPECT_DOUBLE_EQ(s.q.back()[0], 1.5);
  EXPECT_EQ(s.qd[at[1]][0], 0.0);
  EXPECT_EQ(s.qd.back()[0], 0.0);
  // The first move slowed by k: q(t) = q0(t / k), dq = q0'(t / k) / k, ddq = q0'' / k^2.
  const double k = n1 * step / T1, a = 2.0;
  ASSERT_GE(k, 1.0);
  for (int i = 0; i <= n1; ++i) {
    const double t0 = i * step / k;
    const double q = t0 <= T1 / 2 ? 0.5 * a * t0 * t0 : 1.0 - 0.5 * a * (T1 - t0) * (T1 - t0);
    const double qd = t0 <= T1 / 2 ? a * t0 : a * (T1 - t0);
    EXPECT_NEAR(s.q[i][0], q, 1e-12) << i;
    EXPECT_NEAR(s.qd[i][0], qd / k, 1e-12) << i;
    if (i < n1) EXPECT_NEAR(std::abs(s.qdd[i][0]), a / (k * k), 1e-12) << i;
  }
  // Backward differences of the samples agree with their velocities (Timor's q/dq note).
  for (std::size_t i = 1; i < s.t.size(); ++i)
    EXPECT_NEAR((s.q[i][0] - s.q[i - 1][0]) / step, 0.5 * (s.qd[i][0] + s.qd[i - 1][0]), 0.05) << i;
}

TEST(CobraSolution, NamesTheTaskGoalsModulesAndBase) {
  double T1 = 0.0;
  const TrajectoryRows rows = twoMoves(&T1);
  task::CobraTask cobra;
  cobra.id = "simple/T";
  cobra.time_step = 0.05;
  cobra.module_set = "hebi-x";
  cobra.goal_ids = {"a", "b"};
  CobraSolutionInput in;
  in.task = &cobra;
  in.modules = {"X5-9", "link", "end-effector"};
  in.base_pose.translation() = Eigen::Vector3d(1, 2, 3);
  in.rows = &rows;
  in.goal_targets = {0, 1};
  in.goal_rows = {0, 4};
  const auto j = nlohmann::json::parse(cobraSolutionJson(in));
  EXPECT_EQ(j["taskID"], "simple/T");
  EXPECT_EQ(j["moduleSet"], "hebi-x");
  EXPECT_EQ(j["moduleOrder"].size(), 3u);
  EXPECT_EQ(j["moduleConnection"].size(), 2u);
  EXPECT_EQ(j["basePose"][0][1][3], 2.0);
  const auto& traj = j["trajectory"];
  const std::size_t n = traj["t"].size();
  EXPECT_EQ(traj["q"].size(), n);
  EXPECT_EQ(traj["dq"].size(), n);
  EXPECT_EQ(traj["ddq"].size(), n);
  EXPECT_EQ(traj["goal2time"]["a"], 0.0);
  EXPECT_EQ(traj["goal2time"]["b"], traj["t"][n - 1]);
  EXPECT_EQ(j["cost"], traj["t"][n - 1]);
  for (const char* key : {"version", "author", "email", "affiliation", "date", "computationTime", "processorName", "costFunction"})
    EXPECT_TRUE(j.contains(key)) << key;
}

// A pause repeats the sample of the goal before it, still (dq and ddq zero), for its
// duration in whole steps; the motion goes on a step later, as it was.
TEST(CobraSolution, APauseHoldsTheArmStillAfterItsGoal) {
  double T1 = 0.0;
  const TrajectoryRows rows = twoMoves(&T1);
  task::CobraTask cobra;
  cobra.id = "simple/T";
  cobra.time_step = 0.1;
  cobra.goal_ids = {"a", "b"};
  cobra.pauses = {{"start", 0.1, -1}, {"mid", 0.25, 0}};
  CobraSolutionInput in;
  in.task = &cobra;
  in.modules = {"m"};
  in.rows = &rows;
  in.goal_targets = {0, 1};
  in.goal_rows = {2, 4};  // the goals at q = 1 and 1.5
  const auto j = nlohmann::json::parse(cobraSolutionJson(in));
  const auto& traj = j["trajectory"];
  auto index = [&](const char* id) {
    const double t = traj["goal2time"][id];
    return static_cast<std::size_t>(std::lround(t / 0.1));
  };
  const std::size_t start = index("start"), a = index("a"), mid = index("mid"), b = index("b");
  EXPECT_EQ(start, 1u);  // 0.1 s held from sample 0
  EXPECT_EQ(mid - a, 3u);  // 0.25 s: 3 steps
  EXPECT_LT(a, mid);
  EXPECT_LT(mid, b);
  for (std::size_t k = a; k <= mid; ++k) {
    EXPECT_EQ(traj["q"][k][0], 1.0) << k;
    EXPECT_EQ(traj["dq"][k][0], 0.0) << k;
    EXPECT_EQ(traj["ddq"][k][0], 0.0) << k;
  }
  EXPECT_EQ(traj["q"][mid + 1][0], 1.0);  // the step the motion goes on from
  EXPECT_GT(traj["ddq"][mid + 1][0], 0.0);
  EXPECT_GT(traj["q"][mid + 2][0], 1.0);
  EXPECT_EQ(traj["q"][b][0], 1.5);
}

}  // namespace
}  // namespace modsynth::results
