// The seeder's Jacobian blocks against a central difference of its residuals, on a HEBI
// task with a tip axis, a full orientation, obstacles and torque limits.
#include "modsynth/synth/target_seeder.hpp"

#include <random>
#include <string>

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

// Checks every Jacobian block of the seeder on `task_text` at four random points;
// returns how many hinge residuals (the rows after a target's own) were active.
int checkJacobianBlocks(const std::string& task_text) {
  const task::TaskSpec task = task::readTaskText(task_text, "seed.yaml");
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
    std::vector<SeedJacobianBlock> blocks;
    seeder.residuals(z, ws, r, &blocks);
    if (static_cast<int>(blocks.size()) != T) return ADD_FAILURE() << blocks.size() << " blocks for " << T << " targets", 0;
    // Each block as the dense rows of its target: a residual not in it has no gradient.
    std::vector<Eigen::MatrixXd> J(T);
    for (int i = 0; i < T; ++i) {
      const int first = seeder.firstResidual(i);
      J[i] = Eigen::MatrixXd::Zero(seeder.firstResidual(i + 1) - first, m + n);
      for (int e = 0; e < blocks[i].rows(); ++e) {
        const int row = blocks[i].residual[e] - first;
        if (row < 0 || row >= J[i].rows()) return ADD_FAILURE() << "block " << i << " has residual " << row + first, 0;
        J[i].row(row) = blocks[i].J.row(e);
      }
    }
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
      if (J[i].cols() != m + n) return ADD_FAILURE() << "block " << i << " has " << J[i].cols() << " columns", 0;
      const int q = m + i * n;
      EXPECT_TRUE(close(J[i].leftCols(m), Jfd.block(first, 0, rows, m))) << "target " << i << ", design columns";
      EXPECT_TRUE(close(J[i].rightCols(n), Jfd.block(first, q, rows, n))) << "target " << i << ", joint columns";
      Eigen::MatrixXd others = Jfd.middleRows(first, rows);
      others.leftCols(m).setZero();
      others.middleCols(q, n).setZero();
      EXPECT_TRUE(close(others, Eigen::MatrixXd::Zero(rows, N))) << "target " << i << " moves with other joints";
      const int hinges = rows - (3 + (task.targets[i].tip_axis ? 3 : 0) + (task.targets[i].rpy_deg ? 9 : 0));
      hinges_seen += static_cast<int>((r.segment(first, rows).tail(hinges).array() != 0.0).count());
      first += rows;
    }
    EXPECT_EQ(first, r.size());
  }
  return hinges_seen;
}

TEST(TargetSeeder, JacobianBlocksMatchACentralDifference) {
  EXPECT_GT(checkJacobianBlocks(testing::kHebiTaskEveryRow), 0)
      << "no clearance or torque hinge was active: the test covers only the target rows";
}

TEST(TargetSeeder, JointLimitHingesMatchACentralDifference) {
  std::string text = testing::kHebiTaskEveryRow;
  const std::string modules = "robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector]}";
  ASSERT_NE(text.find(modules), std::string::npos);
  text.replace(text.find(modules), modules.size(),
               "robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector], "
               "joint_limits: {min: -0.5, max: 0.8}}");
  const int with_limits = checkJacobianBlocks(text);
  // Joints drawn in [-3, 3] fall outside [-0.5, 0.8] (and each turn of it) most of the time.
  EXPECT_GT(with_limits, checkJacobianBlocks(testing::kHebiTaskEveryRow) + 10);
}

}  // namespace
}  // namespace modsynth::synth
