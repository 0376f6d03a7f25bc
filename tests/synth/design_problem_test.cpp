// The whole NLP's objective gradient, constraint Jacobian and Lagrangian Hessian against
// central finite differences, on a HEBI task with every kind of row and on a dh task.
#include "modsynth/synth/design_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/lagrangian_hessian.hpp"
#include "modsynth/task/task_reader.hpp"
#include "test_support.hpp"

namespace modsynth::synth {
namespace {

const char* kDhTask = R"(format: 1
catalog: dh
robot: {modules: [dh-module, dh-module, dh-module]}
targets:
  - {position: [0.4, 0.1, 0.3]}
  - {position: [0.3, -0.2, 0.2]}
obstacles:
  - {type: sphere, center: [0.3, 0.0, 0.2], radius: 0.1}
waypoints_per_target: 3
)";

model::Chain chainFor(const task::TaskSpec& t) { return model::buildChain(t.catalog, t.robot.modules, chainOptions(t)); }

// A task's waypoint model and what it refers to.
struct TaskProblem {
  explicit TaskProblem(const std::string& text) : task(task::readTaskText(text, "nlp.yaml")) {}
  TaskProblem(const TaskProblem&) = delete;  // the model refers to the members
  task::TaskSpec task;
  model::Chain chain = chainFor(task);
  scene::Scene scene{task};
  constraints::WaypointModel model{chain, task, scene};
};
// The HEBI task with every kind of row.
struct HebiProblem : TaskProblem {
  HebiProblem() : TaskProblem(testing::kHebiTaskEveryRow) {}
};

void checkProblemDerivatives(const char* text, unsigned seed) {
  const TaskProblem t(text);
  const DesignProblem problem(t.model);
  ProblemWorkspace ws(problem);
  std::mt19937 rng(seed);
  Eigen::VectorXd lo, hi;
  problem.variableBounds(lo, hi);
  lo.tail(problem.numVariables() - problem.numDesign()).setConstant(-3.0);
  hi.tail(problem.numVariables() - problem.numDesign()).setConstant(3.0);
  std::vector<int> rows, cols;
  problem.jacobianStructure(rows, cols);
  ASSERT_EQ(static_cast<int>(rows.size()), problem.numJacobianNonzeros());
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = testing::uniformIn(rng, lo, hi);
    DesignProblem::Evaluation ev;
    problem.evaluate(x, ws, ev);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(problem.numConstraints(), problem.numVariables());
    for (std::size_t i = 0; i < rows.size(); ++i) J(rows[i], cols[i]) += ev.jac[i];
    Eigen::MatrixXd Jfd(problem.numConstraints(), problem.numVariables());
    Eigen::VectorXd gfd(problem.numVariables());
    const double h = 1e-6;
    for (int c = 0; c < problem.numVariables(); ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      DesignProblem::Evaluation ep, em;
      problem.evaluate(xp, ws, ep);
      problem.evaluate(xm, ws, em);
      Jfd.col(c) = (ep.g - em.g) / (2 * h);
      gfd[c] = (ep.f - em.f) / (2 * h);
    }
    EXPECT_TRUE(testing::compareMatrices(ev.grad, gfd, 1e-5 * std::max(1.0, gfd.cwiseAbs().maxCoeff())));
    EXPECT_TRUE(testing::compareMatrices(J, Jfd, 1e-5 * std::max(1.0, Jfd.cwiseAbs().maxCoeff())));
  }
}

TEST(DesignProblem, HebiGradientsAndJacobianMatchFiniteDifferences) { checkProblemDerivatives(testing::kHebiTaskEveryRow, 11); }
TEST(DesignProblem, DhGradientsAndJacobianMatchFiniteDifferences) { checkProblemDerivatives(kDhTask, 12); }


// Load rows: a module's headroom (kg), linear in the link extensions after it.
TEST(DesignProblem, LoadRowsMatchFiniteDifferences) {
  std::string text = testing::kHebiTaskEveryRow;
  const std::string robot = "robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector]}";
  ASSERT_NE(text.find(robot), std::string::npos);
  text.replace(text.find(robot), robot.size(),
               "robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector], "
               "max_carried_mass: {X8-16: 3, link: 2.5, X5-4: 1}}");
  const TaskProblem loads(text);
  const auto& model = loads.model;
  ASSERT_EQ(loads.chain.carried_limits.size(), 5u);  // X8-16, three links, X5-4
  HebiProblem without;  // the same task without load limits: five design rows fewer
  EXPECT_EQ(model.numPathRows(true) - model.numPathRows(false),
            without.model.numPathRows(true) - without.model.numPathRows(false) + 5);
  EXPECT_EQ(model.numPathRows(false), without.model.numPathRows(false));
  checkProblemDerivatives(text.c_str(), 13);
}

TEST(DesignProblem, LayoutPutsTargetsEveryWPlusOneWaypoints) {
  const HebiProblem h;
  const auto& chain = h.chain;
  const DesignProblem problem(h.model);
  EXPECT_EQ(problem.numWaypoints(), 7);  // 3 targets, 2 between each
  EXPECT_EQ(problem.waypointTarget(0), 0);
  EXPECT_EQ(problem.waypointTarget(3), 1);
  EXPECT_EQ(problem.waypointTarget(6), 2);
  EXPECT_EQ(problem.waypointTarget(4), -1);
  EXPECT_EQ(problem.numVariables(), chain.numDesign() + 7 * 3);
  // point() lays out what design() and joints() read back.
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(problem.numVariables(), -1.0, 2.0);
  std::vector<Eigen::VectorXd> waypoints;
  for (int k = 0; k < problem.numWaypoints(); ++k) waypoints.push_back(problem.joints(x, k));
  EXPECT_EQ(problem.point(problem.design(x), waypoints), x);
}

// The NLP on the rows near their bounds: every row it keeps is the full problem's row
// (value, bounds, Jacobian entries), every target and torque row is kept, and of the
// clearance rows exactly those within `near` of their bound, or named by `extra`.
TEST(DesignProblem, NearRowsAreTheFullProblemsRowsCloseToTheirBounds) {
  const HebiProblem h;
  const auto& task = h.task;
  const auto& model = h.model;
  const DesignProblem full(model);
  ProblemWorkspace ws(full);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd lo, hi;
  full.variableBounds(lo, hi);
  Eigen::VectorXd x(full.numVariables());
  for (int i = 0; i < x.size(); ++i) x[i] = i < full.numDesign() ? 0.5 * (lo[i] + hi[i]) : u(rng);
  const double near = 0.05;
  const DesignProblem reduced = full.nearRows(x, near);
  ASSERT_LT(reduced.numConstraints(), full.numConstraints());
  ASSERT_GT(reduced.numConstraints(), 0);
  DesignProblem::Evaluation ef, er;
  full.evaluate(x, ws, ef);
  ProblemWorkspace wr(reduced);
  reduced.evaluate(x, wr, er);
  EXPECT_EQ(ef.f, er.f);
  EXPECT_EQ(ef.grad, er.grad);
  Eigen::VectorXd flo, fhi, rlo, rhi;
  full.constraintBounds(flo, fhi);
  reduced.constraintBounds(rlo, rhi);
  std::vector<int> frow, fcol, rrow, rcol;
  full.jacobianStructure(frow, fcol);
  reduced.jacobianStructure(rrow, rcol);
  ASSERT_EQ(static_cast<int>(rrow.size()), reduced.numJacobianNonzeros());
  // Walk the full rows in order; each kept one must be the next reduced row.
  const int per_row = full.numDesign() + full.numJoints();
  int next = 0;
  const auto& targets = task.targets;
  int row = 0;
  for (int k = 0; k < full.numWaypoints(); ++k) {
    const int t = full.waypointTarget(k);
    model.evaluate(ws.wp, full.joints(x, k), full.design(x), t >= 0 ? &targets[t] : nullptr, false, k == 0);
    for (int r = 0; r < ws.wp.rows.count; ++r, ++row) {
      const auto kind = model.rowKind(t >= 0 ? &targets[t] : nullptr, r);
      const bool clearance = kind == constraints::RowKind::Obstacle || kind == constraints::RowKind::SelfCollision;
      const bool want = !clearance || ws.wp.rows.value[r] - ws.wp.rows.lower[r] < near;
      const bool is_next = next < reduced.numConstraints() && er.g[next] == ef.g[row] && rlo[next] == flo[row] &&
                           rhi[next] == fhi[row] &&
                           er.jac.segment(next * per_row, per_row) == ef.jac.segment(row * per_row, per_row);
      if (want) {
        ASSERT_TRUE(is_next) << "waypoint " << k << " row " << r;
        EXPECT_EQ(rcol[next * per_row], fcol[row * per_row]);
        ++next;
      }
    }
  }
  EXPECT_EQ(next, reduced.numConstraints());
  EXPECT_EQ(row, full.numConstraints());
  // `extra` keeps what an earlier reduction kept, wherever x has moved to.
  Eigen::VectorXd y = x;
  y.tail(full.numVariables() - full.numDesign()).array() += 0.7;
  const DesignProblem again = full.nearRows(y, near, &reduced);
  const DesignProblem alone = full.nearRows(y, near);
  EXPECT_GE(again.numConstraints(), std::max(reduced.numConstraints(), alone.numConstraints()));
}

// A target whose tool lies inside the polytope inscribed in its position ball keeps
// the polytope (the slabs at its bound, no ball row); one outside it keeps the ball, and
// so does a later reduction of it. The full problem has the slabs at the tolerance and
// the ball at 0.9 of it, as the closed form says.
TEST(DesignProblem, NearRowsHoldAStartInsideThePolytopeToIt) {
  const TaskProblem probe(kDhTask);
  const model::Chain& chain = probe.chain;
  const constraints::WaypointModel& probe_model = probe.model;
  const DesignProblem probe_problem(probe_model);
  ProblemWorkspace pw(probe_problem);
  Eigen::VectorXd lo, hi;
  probe_problem.variableBounds(lo, hi);
  Eigen::VectorXd x = 0.5 * (lo + hi);
  x.tail(x.size() - probe_problem.numDesign()).setConstant(0.4);
  // The tool where x puts it at the first target, and a target there, 0.5 tol off along
  // y: inside the polytope (0.726 tol along an axis). The second target stays far off.
  const int k0 = probe_problem.targetWaypoint(0), k1 = probe_problem.targetWaypoint(1);
  probe_model.evaluate(pw.wp, probe_problem.joints(x, k0), probe_problem.design(x), nullptr, false);
  const Eigen::Vector3d tool = pw.wp.kin.p[chain.toolFrame()];
  const double tol = 0.01;
  std::string text = kDhTask;
  const std::string first = "  - {position: [0.4, 0.1, 0.3]}";
  ASSERT_NE(text.find(first), std::string::npos);
  text.replace(text.find(first), first.size(),
               fmt::format("  - {{position: [{}, {}, {}], tolerance: {{position: {}}}}}", tool.x(), tool.y() - 0.5 * tol,
                           tool.z(), tol));
  const TaskProblem edge(text);
  const task::TaskSpec& task = edge.task;
  const constraints::WaypointModel& model = edge.model;
  const DesignProblem full(model);
  ProblemWorkspace ws(full);
  const DesignProblem reduced = full.nearRows(x, 0.05);
  // Which model rows each reduction keeps at a waypoint, read back through its row
  // values: the model's rows at x, in order, matched one by one.
  auto rowsAt = [&](const DesignProblem& p, int k, std::vector<int>* kept, Eigen::VectorXd* lower, Eigen::VectorXd* upper) {
    ProblemWorkspace w(p);
    DesignProblem::Evaluation e;
    p.evaluate(x, w, e);
    Eigen::VectorXd plo, phi;
    p.constraintBounds(plo, phi);
    int offset = 0;
    for (int j = 0; j < k; ++j) {
      const int t = p.waypointTarget(j);
      model.evaluate(ws.wp, p.joints(x, j), p.design(x), t >= 0 ? &task.targets[t] : nullptr, false, j == 0);
      for (int r = 0; r < ws.wp.rows.count; ++r) offset += p.keeps(j, r);
    }
    const int t = p.waypointTarget(k);
    model.evaluate(ws.wp, p.joints(x, k), p.design(x), &task.targets[t], false, k == 0);
    kept->clear();
    lower->resize(ws.wp.rows.count);
    upper->resize(ws.wp.rows.count);
    for (int r = 0; r < ws.wp.rows.count; ++r) {
      if (!p.keeps(k, r)) continue;
      EXPECT_EQ(e.g[offset], ws.wp.rows.value[r]) << "waypoint " << k << " row " << r;
      kept->push_back(r);
      (*lower)[r] = plo[offset];
      (*upper)[r] = phi[offset];
      ++offset;
    }
  };
  std::vector<int> kept;
  Eigen::VectorXd rlo, rhi;
  using constraints::kPositionBallRow;
  using constraints::kPositionSlabs;
  const double slab = 0.9 * constraints::kPositionInscribed * tol;
  rowsAt(reduced, k0, &kept, &rlo, &rhi);
  EXPECT_EQ(std::count(kept.begin(), kept.end(), kPositionBallRow), 0);
  for (int r = 0; r < kPositionSlabs; ++r) {
    ASSERT_EQ(std::count(kept.begin(), kept.end(), r), 1) << r;
    EXPECT_DOUBLE_EQ(rlo[r], -slab);
    EXPECT_DOUBLE_EQ(rhi[r], slab);
  }
  // The second target (tolerance 1 mm, the tool far off): the ball and the slabs at tol.
  const double tol1 = task.targets[1].tolerance.position;
  rowsAt(reduced, k1, &kept, &rlo, &rhi);
  ASSERT_EQ(std::count(kept.begin(), kept.end(), kPositionBallRow), 1);
  EXPECT_EQ(rhi[0], tol1);
  const double radius = 0.9 * tol1, delta = 0.2 * radius;
  EXPECT_DOUBLE_EQ(rhi[kPositionBallRow], std::sqrt(radius * radius + delta * delta));
  model.evaluate(ws.wp, full.joints(x, k1), full.design(x), &task.targets[1], false);
  const double e = (ws.wp.kin.p[chain.toolFrame()] - task.targets[1].position).norm();
  EXPECT_NEAR(ws.wp.rows.value[kPositionBallRow], std::sqrt(e * e + delta * delta), 1e-15);
  // The full problem: the ball at the first target too, with the slabs at tol.
  rowsAt(full, k0, &kept, &rlo, &rhi);
  ASSERT_EQ(std::count(kept.begin(), kept.end(), kPositionBallRow), 1);
  EXPECT_EQ(rhi[0], tol);
  // A reduction from a point outside the polytope, then one from inside it that keeps
  // the first: the ball stays (an NLP in the ball may end outside the polytope).
  Eigen::VectorXd y = x;
  y.tail(y.size() - full.numDesign()).array() += 0.3;
  const DesignProblem outside = full.nearRows(y, 0.05);
  rowsAt(outside, k0, &kept, &rlo, &rhi);
  ASSERT_EQ(std::count(kept.begin(), kept.end(), kPositionBallRow), 1);
  const DesignProblem back = full.nearRows(x, 0.05, &outside);
  rowsAt(back, k0, &kept, &rlo, &rhi);
  EXPECT_EQ(std::count(kept.begin(), kept.end(), kPositionBallRow), 1);
}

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

// Evaluating only the waypoints whose joints moved gives what a whole evaluation gives.
TEST(DesignProblem, EvaluatingTheMovedWaypointsEqualsAWholeEvaluation) {
  const HebiProblem h;
  const DesignProblem problem(h.model);
  ProblemWorkspace ws(problem), whole_ws(problem);
  std::mt19937 rng(31);
  Eigen::VectorXd lo, hi;
  problem.variableBounds(lo, hi);
  const Eigen::VectorXd x = testing::uniformIn(rng, lo, hi);
  DesignProblem::Evaluation at_x, moved, whole;
  problem.evaluate(x, ws, at_x);
  moved = at_x;
  std::vector<char> which(problem.numWaypoints(), 0);
  Eigen::VectorXd y = x;
  for (int k = 1; k < problem.numWaypoints(); k += 3) {
    which[k] = 1;
    y.segment(problem.numDesign() + k * problem.numJoints(), problem.numJoints()).array() += 0.1;
  }
  problem.evaluateMoved(y, which, ws, moved);
  problem.evaluate(y, whole_ws, whole);
  EXPECT_EQ(moved.f, whole.f);
  EXPECT_EQ(moved.grad, whole.grad);
  EXPECT_EQ(moved.g, whole.g);
  EXPECT_EQ(moved.jac, whole.jac);
  EXPECT_NE(moved.g, at_x.g);
}

// Random points for the Hessian's tests: the design within its bounds, every joint in
// [-3, 3], the multipliers in [-2, 2].
struct HessianPoints {
  HessianPoints(const DesignProblem& p, unsigned seed) : problem(p), rng(seed) {
    p.variableBounds(lo, hi);
    lo.tail(p.numVariables() - p.numDesign()).setConstant(-3.0);
    hi.tail(p.numVariables() - p.numDesign()).setConstant(3.0);
  }
  Eigen::VectorXd x() { return testing::uniformIn(rng, lo, hi); }
  Eigen::VectorXd lambda() {
    return testing::uniformIn(rng, Eigen::VectorXd::Constant(problem.numConstraints(), -2.0),
                              Eigen::VectorXd::Constant(problem.numConstraints(), 2.0));
  }
  const DesignProblem& problem;
  std::mt19937 rng;
  Eigen::VectorXd lo, hi;
};

// The coloured forward-difference Hessian of the Lagrangian against a dense central
// difference of the Lagrangian's gradient, one variable at a time: its values, and that
// the dense Hessian has nothing outside the claimed structure (a waypoint's rows do not
// reach another waypoint's joints; the objective reaches only the next one).
TEST(LagrangianHessian, MatchesDenseCentralDifferencesAndItsStructure) {
  const HebiProblem h;  // the default objective: every term
  const DesignProblem problem(h.model);
  ASSERT_GE(problem.numWaypoints(), 7);  // each colour's group moves 2-3 waypoints
  LagrangianHessian hessian(problem);
  ProblemWorkspace ws(problem);
  HessianPoints points(problem, 21);
  const int N = problem.numVariables();
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd x = points.x();
    const Eigen::VectorXd lambda = points.lambda();
    const double sigma = 0.3;
    Eigen::MatrixXd dense(N, N);
    const double step = 1e-5;
    for (int c = 0; c < N; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += step;
      xm[c] -= step;
      dense.col(c) = (lagrangianGradient(problem, xp, sigma, lambda, ws) -
                      lagrangianGradient(problem, xm, sigma, lambda, ws)) / (2 * step);
    }
    DesignProblem::Evaluation at_x;
    problem.evaluate(x, ws, at_x);
    Eigen::VectorXd values(hessian.numNonzeros());
    hessian.values(x, ws, at_x, sigma, lambda, values);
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

// The Hessian's evaluations in parallel give the same bits as on one thread (each
// group's evaluation is independent, and the threads write separate columns).
TEST(LagrangianHessian, TheSameBitsOnSeveralThreads) {
  const HebiProblem h;
  const DesignProblem problem(h.model);
  ProblemWorkspace ws(problem);
  HessianPoints points(problem, 5);
  LagrangianHessian one(problem, 1), two(problem, 2), three(problem, 3);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = points.x();
    const Eigen::VectorXd lambda = points.lambda();
    DesignProblem::Evaluation at_x;
    problem.evaluate(x, ws, at_x);
    Eigen::VectorXd v1(one.numNonzeros()), v2(two.numNonzeros()), v3(three.numNonzeros());
    one.values(x, ws, at_x, 0.7, lambda, v1);
    two.values(x, ws, at_x, 0.7, lambda, v2);
    three.values(x, ws, at_x, 0.7, lambda, v3);
    ASSERT_TRUE(v1.allFinite());
    EXPECT_GT(v1.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size())) << "trial " << trial;
    EXPECT_EQ(0, std::memcmp(v1.data(), v3.data(), sizeof(double) * v1.size())) << "trial " << trial;
  }
}

// A link parallel to a box's face: the closest point of its segment jumps from one end
// to the other as the link tilts, so the row's gradient is discontinuous there. A
// difference across the jump is |jump| / step, not curvature; the Hessian leaves it out
// (Ipopt answered such entries, 1e7 and more, with its largest regularization).
TEST(LagrangianHessian, LeavesOutTheJumpOfAGradientAtAKink) {
  const task::TaskSpec task = task::readTaskText(R"(format: 1
catalog: dh
robot: {modules: [dh-module, dh-module]}
targets:
  - {position: [0.5, 0.2, 0.0]}
obstacles:
  - {type: box, center: [0.3, 0.0, -0.1], size: [2.0, 2.0, 0.1]}
waypoints_per_target: 0
)", "kink.yaml");
  const model::Chain chain = chainFor(task);
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  const DesignProblem problem(model);
  ProblemWorkspace ws(problem);
  // Twists 0: both links in the plane z = 0, 5 cm above the box's top face.
  Eigen::VectorXd d = 0.5 * (chain.designLower() + chain.designUpper());
  for (int i = 0; i < chain.numDesign(); ++i) {
    if (chain.design[i].name.find("twist") != std::string::npos) d[i] = 0.0;
    if (chain.design[i].name.find("length") != std::string::npos) d[i] = 0.3;
  }
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(problem.numConstraints());
  LagrangianHessian hessian(problem);
  Eigen::VectorXd values(hessian.numNonzeros());
  const int N = problem.numVariables();
  // A twist's forward step tilts the outer link down or up, by the elbow's sign: one of
  // the two differences crosses the jump.
  for (const double elbow : {0.4, -0.4}) {
    const Eigen::VectorXd x = problem.pathThrough(d, {Eigen::Vector2d(0.2, elbow)});
    DesignProblem::Evaluation at_x;
    problem.evaluate(x, ws, at_x);
    hessian.values(x, ws, at_x, 0.0, lambda, values);
    // The jump is there: a central difference of the Lagrangian's gradient sees it.
    double jump = 0.0;
    for (int c = 0; c < N; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += 1e-7;
      xm[c] -= 1e-7;
      jump = std::max(jump, ((lagrangianGradient(problem, xp, 0.0, lambda, ws) -
                              lagrangianGradient(problem, xm, 0.0, lambda, ws)) / 2e-7).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(jump, 1e5) << "elbow " << elbow;
    EXPECT_LT(values.cwiseAbs().maxCoeff(), 10.0) << "elbow " << elbow << ": " << values.transpose();
  }
}

}  // namespace
}  // namespace modsynth::synth
