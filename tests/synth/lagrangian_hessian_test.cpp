// The coloured forward-difference Hessian of the Lagrangian against a dense central
// difference of the Lagrangian's gradient, one variable at a time: its values, and
// that the dense Hessian has nothing outside the claimed structure (a waypoint's rows
// do not reach another waypoint's joints; the objective reaches only the next one).
#include "modsynth/synth/lagrangian_hessian.hpp"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/task/task_reader.hpp"
#include "test_support.hpp"

namespace modsynth::synth {
namespace {

// Every kind of row and every objective term, 4 waypoints per gap (so the colouring's
// groups hold several waypoints each).
const char* kTask = R"(format: 1
catalog: hebi-x
robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector]}
link_length: {min: 0.05, max: 0.5}
base: {region: {min: [-0.1, -0.1, 0], max: [0.1, 0.1, 0.1]}}
targets:
  - {position: [0.4, 0.1, 0.3], tip_axis: [0, 0, -1]}
  - {position: [0.3, -0.2, 0.2], rpy_deg: [180, 0, 30]}
  - {position: [0.2, 0.3, 0.4]}
obstacles:
  - {type: sphere, center: [0.3, 0.0, 0.2], radius: 0.1}
  - {type: ground, z: -0.3}
payload: 0.2
waypoints_per_target: 4
objective: {path: 500, joints: 200, torque: 20, length: 1}
)";

Eigen::VectorXd lagrangianGradient(const DesignProblem& p, const Eigen::VectorXd& x, double sigma,
                                   const Eigen::VectorXd& lambda, ProblemWorkspace& ws) {
  std::vector<int> rows, cols;
  p.jacobianStructure(rows, cols);
  DesignProblem::Evaluation e;
  p.evaluate(x, ws, e);
  Eigen::VectorXd g = sigma * e.grad;
  for (std::size_t i = 0; i < rows.size(); ++i) g[cols[i]] += lambda[rows[i]] * e.jac[i];
  return g;
}

TEST(LagrangianHessian, MatchesDenseCentralDifferencesAndItsStructure) {
  const task::TaskSpec task = task::readTaskText(kTask, "hessian.yaml");
  const model::Chain chain = model::buildChain(task.catalog, task.robot.modules, chainOptions(task));
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  const DesignProblem problem(model);
  ASSERT_GE(problem.numWaypoints(), 9);
  const LagrangianHessian hessian(problem);
  ProblemWorkspace ws(problem);
  std::mt19937 rng(21);
  Eigen::VectorXd lo, hi;
  problem.variableBounds(lo, hi);
  lo.tail(problem.numVariables() - problem.numDesign()).setConstant(-3.0);
  hi.tail(problem.numVariables() - problem.numDesign()).setConstant(3.0);
  const int N = problem.numVariables();
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd x = testing::uniformIn(rng, lo, hi);
    const Eigen::VectorXd lambda =
        testing::uniformIn(rng, Eigen::VectorXd::Constant(problem.numConstraints(), -2.0),
                           Eigen::VectorXd::Constant(problem.numConstraints(), 2.0));
    const double sigma = 0.3;
    Eigen::MatrixXd dense(N, N);
    const double h = 1e-5;
    for (int c = 0; c < N; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      dense.col(c) = (lagrangianGradient(problem, xp, sigma, lambda, ws) -
                      lagrangianGradient(problem, xm, sigma, lambda, ws)) / (2 * h);
    }
    DesignProblem::Evaluation at_x;
    problem.evaluate(x, ws, at_x);
    Eigen::VectorXd values(hessian.numNonzeros());
    hessian.values(x, at_x, sigma, lambda, ws, values);
    const double scale = std::max(1.0, dense.cwiseAbs().maxCoeff());
    Eigen::MatrixXd ours = Eigen::MatrixXd::Zero(N, N);
    std::set<std::pair<int, int>> structure;
    for (int e = 0; e < hessian.numNonzeros(); ++e) {
      const int r = hessian.rows()[e], c = hessian.cols()[e];
      ASSERT_GE(r, c);
      ASSERT_TRUE(structure.insert({r, c}).second) << "entry (" << r << ", " << c << ") twice";
      ours(r, c) = values[e];
    }
    Eigen::MatrixXd lower = dense.triangularView<Eigen::Lower>();
    EXPECT_TRUE(testing::compareMatrices(ours, lower, 2e-4 * scale));
    // Outside the structure the dense Hessian is zero (to its differencing noise).
    double outside = 0.0;
    for (int c = 0; c < N; ++c)
      for (int r = c; r < N; ++r)
        if (!structure.count({r, c})) outside = std::max(outside, std::abs(dense(r, c)));
    EXPECT_LT(outside, 1e-6 * scale);
  }
}

}  // namespace
}  // namespace modsynth::synth
