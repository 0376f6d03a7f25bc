// The seeder's Jacobian blocks against a central difference of its residuals, on a HEBI
// task with a tip axis, a full orientation, obstacles and torque limits.
#include "modsynth/synth/target_seeder.hpp"

#include <random>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/task/task_reader.hpp"
#include "test_support.hpp"

namespace modsynth::synth {
namespace {

// Within a tolerance relative to the larger entry: residuals are errors over tolerances.
::testing::AssertionResult close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return testing::compareMatrices(actual, expected, 1e-6 * (1.0 + expected.cwiseAbs().maxCoeff()));
}

TEST(TargetSeeder, JacobianBlocksMatchACentralDifference) {
  const task::TaskSpec task = task::readTaskText(testing::kHebiTaskEveryRow, "seed.yaml");
  const model::Chain chain = model::buildChain(task.catalog, task.robot.modules, chainOptions(task));
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  const TargetSeeder seeder(model);
  constraints::WaypointWorkspace ws(model);
  const int m = chain.numDesign(), n = chain.numJoints(), T = static_cast<int>(task.targets.size());
  const int N = m + T * n;
  Eigen::VectorXd lo(N), hi(N);
  lo << chain.designLower(), Eigen::VectorXd::Constant(T * n, -3.0);
  hi << chain.designUpper(), Eigen::VectorXd::Constant(T * n, 3.0);
  std::mt19937 rng(11);
  int hinges_seen = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd z = testing::uniformIn(rng, lo, hi);
    Eigen::VectorXd r;
    std::vector<Eigen::MatrixXd> J;
    seeder.residuals(z, ws, r, &J);
    ASSERT_EQ(static_cast<int>(J.size()), T);
    Eigen::MatrixXd Jfd(r.size(), N);
    const double h = 1e-6;
    for (int c = 0; c < N; ++c) {
      Eigen::VectorXd zp = z, zm = z, rp, rm;
      zp[c] += h;
      zm[c] -= h;
      seeder.residuals(zp, ws, rp, nullptr);
      seeder.residuals(zm, ws, rm, nullptr);
      Jfd.col(c) = (rp - rm) / (2.0 * h);
    }
    // Target i's rows follow target i - 1's; they touch d and q_i only.
    int first = 0;
    for (int i = 0; i < T; ++i) {
      const int rows = static_cast<int>(J[i].rows());
      ASSERT_EQ(J[i].cols(), m + n);
      const int q = m + i * n;
      EXPECT_TRUE(close(J[i].leftCols(m), Jfd.block(first, 0, rows, m))) << "target " << i << ", design columns";
      EXPECT_TRUE(close(J[i].rightCols(n), Jfd.block(first, q, rows, n))) << "target " << i << ", joint columns";
      Eigen::MatrixXd others = Jfd.middleRows(first, rows);
      others.leftCols(m).setZero();
      others.middleCols(q, n).setZero();
      EXPECT_TRUE(close(others, Eigen::MatrixXd::Zero(rows, N))) << "target " << i << " moves with other joints";
      hinges_seen += static_cast<int>((r.segment(first, rows).tail(model.numPathRows()).array() != 0.0).count());
      first += rows;
    }
    EXPECT_EQ(first, r.size());
  }
  EXPECT_GT(hinges_seen, 0) << "no clearance or torque hinge was active: the test covers only the target rows";
}

}  // namespace
}  // namespace modsynth::synth
