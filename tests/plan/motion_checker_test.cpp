// The bounds the motion checker advances by: on DH and HEBI arms (brackets, offsets
// along joint axes) with obstacles, no row's value changes along a straight joint motion
// by more than its lever times the joint steps, measured by evaluating the rows.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/plan/motion_checker.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::plan {
namespace {

// Largest (change of row r between q and q + dq) / (its bound), over rows and draws;
// and how many rows a waypoint has.
struct LeverCheck {
  double worst_ratio = 0.0;
  int rows = 0;
};

LeverCheck checkLevers(const char* yaml, std::uint64_t seed, double step) {
  const task::TaskSpec task = task::readTaskText(yaml, "t.yaml");
  const model::Chain chain = model::buildChain(task.catalog, task.robot.modules, model::ChainOptions{});
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::VectorXd lo = chain.designLower(), hi = chain.designUpper();
  LeverCheck out;
  constraints::WaypointWorkspace ws(model);
  for (int draw = 0; draw < 40; ++draw) {
    Eigen::VectorXd d(lo.size());
    for (int i = 0; i < d.size(); ++i) d[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    const MotionChecker checker(model, d);
    const Eigen::MatrixXd& lever = checker.rowLevers();
    const int n = chain.numJoints();
    Eigen::VectorXd q(n), dq(n);
    for (int j = 0; j < n; ++j) q[j] = -M_PI + 2.0 * M_PI * u(rng), dq[j] = step * (2.0 * u(rng) - 1.0);
    model.evaluate(ws, q, d, nullptr, false, true);
    const Eigen::VectorXd before = ws.rows.value.head(ws.rows.count);
    model.evaluate(ws, q + dq, d, nullptr, false, true);
    const Eigen::VectorXd after = ws.rows.value.head(ws.rows.count);
    EXPECT_EQ(lever.rows(), before.size());
    out.rows = static_cast<int>(before.size());
    for (int r = 0; r < before.size(); ++r) {
      if (model.rowKind(nullptr, r) == constraints::RowKind::Torque) continue;
      const double change = std::abs(after[r] - before[r]);
      const double bound = lever.row(r).dot(dq.cwiseAbs());
      if (change > 1e-12) out.worst_ratio = std::max(out.worst_ratio, change / bound);
    }
  }
  return out;
}

const char* kDh = R"(format: 1
catalog: dh
robot: {modules: [dh-module, dh-module, dh-module, dh-module]}
link_length: {min: 0.0, max: 0.6}
targets:
  - position: [0.5, 0, 0.2]
obstacles:
  - {type: sphere, center: [0.3, 0.3, 0.2], radius: 0.1}
  - {type: box, center: [-0.3, 0.2, 0.1], size: [0.2, 0.3, 0.4]}
  - {type: ground, z: -0.3}
)";

const char* kHebi = R"(format: 1
catalog: hebi-x
robot: {modules: [X8-16, X5LightLeft, X5-9, link, X5-9, X5HeavyRightOutside, X5-4, link-inline, end-effector]}
targets:
  - position: [0.4, 0, 0.2]
obstacles:
  - {type: sphere, center: [0.2, 0.2, 0.3], radius: 0.08}
  - {type: ground, z: -0.05}
)";

// Small, medium and large joint steps: the bound holds for all and is not vacuous.
void expectLeversBound(const char* yaml, std::uint64_t seed) {
  for (const double step : {0.01, 0.3, 2.0}) {
    const LeverCheck c = checkLevers(yaml, seed, step);
    EXPECT_GT(c.rows, 4);
    EXPECT_LE(c.worst_ratio, 1.0 + 1e-9) << "step " << step;
    EXPECT_GT(c.worst_ratio, 0.05) << "the bounds are not vacuous";
  }
}

TEST(MotionChecker, NoRowChangesFasterThanItsLeverOnADhArm) { expectLeversBound(kDh, 11); }
TEST(MotionChecker, NoRowChangesFasterThanItsLeverOnAHebiArmWithBrackets) { expectLeversBound(kHebi, 12); }

// A module set's arm: body capsules that do not join up, bounded by the hops between
// joint origins (IMPROV's ten-joint arm, and the geometric primitives' five).
std::string moduleSetTask(const std::string& set, const std::string& modules) {
  return "format: 1\ncatalog: " + std::string(MODSYNTH_SOURCE_DIR) + "/data/catalogs/timor/" + set +
         "/modules.json\nrobot: {modules: [" + modules +
         "]}\ntargets:\n  - position: [0.5, 0, 0.4]\nobstacles:\n"
         "  - {type: sphere, center: [0.4, 0.3, 0.4], radius: 0.1}\n"
         "  - {type: box, center: [-0.4, 0.2, 0.3], size: [0.2, 0.3, 0.4]}\n";
}
TEST(MotionChecker, NoRowChangesFasterThanItsLeverOnModuleSetArms) {
  expectLeversBound(moduleSetTask("IMPROV", "'1', '22', '7', '29', '4', '29', '8', '22', '4', '29', '6', '101'").c_str(), 13);
  expectLeversBound(moduleSetTask("geometric_primitive_modules", "base, J2, l_30, J2, i_15, J2, l_30, J2, i_45, J2, i_15, eef").c_str(), 14);
}

// The checker measures a row again only once half of the interval its slack promised
// is used: every motion it calls valid must then be valid at dense samples too. Random
// designs and motions on the DH arm among a sphere, a box and the ground; both verdicts
// occur, so the check is not vacuous.
TEST(MotionChecker, AMotionCalledValidIsValidAtEveryDenseSample) {
  const task::TaskSpec task = task::readTaskText(kDh, "t.yaml");
  const model::Chain chain = model::buildChain(task.catalog, task.robot.modules, model::ChainOptions{});
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::VectorXd lo = chain.designLower(), hi = chain.designUpper();
  const int n = chain.numJoints();
  int valid = 0, refused = 0;
  for (int draw = 0; draw < 30; ++draw) {
    Eigen::VectorXd d(lo.size());
    for (int i = 0; i < d.size(); ++i) d[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    const MotionChecker checker(model, d);
    for (int m = 0; m < 20; ++m) {
      Eigen::VectorXd qa(n), qb(n);
      for (int j = 0; j < n; ++j) qa[j] = -M_PI + 2.0 * M_PI * u(rng), qb[j] = qa[j] + 1.5 * (2.0 * u(rng) - 1.0);
      if (!checker.valid(qa) || !checker.valid(qb)) continue;
      if (!checker.motionValid(qa, qb)) {
        ++refused;
        continue;
      }
      ++valid;
      for (int s = 1; s < 400; ++s)
        ASSERT_TRUE(checker.valid(qa + (qb - qa) * (s / 400.0))) << "draw " << draw << " motion " << m << " at " << s;
    }
  }
  EXPECT_GT(valid, 20);
  EXPECT_GT(refused, 20);
}

// A DH offset along the axis it turns about: the self row of that offset and a part two
// segments on does not depend on that joint, and its lever says so.
TEST(MotionChecker, AJointTurningAPartAboutItsOwnAxisDoesNotBoundItsRows) {
  const task::TaskSpec task = task::readTaskText(kDh, "t.yaml");
  const model::Chain chain = model::buildChain(task.catalog, task.robot.modules, model::ChainOptions{});
  const scene::Scene scene(task);
  const constraints::WaypointModel model(chain, task, scene);
  const Eigen::VectorXd d = 0.5 * (chain.designLower() + chain.designUpper());
  const MotionChecker checker(model, d);
  int zero = 0, moved = 0;
  constraints::WaypointWorkspace ws(model);
  for (int r = 0; r < checker.rowLevers().rows(); ++r) {
    const auto [a, b] = model.pathRowSegments(r);
    if (a < 0 || b < 0) continue;
    for (int j = 0; j < chain.numJoints(); ++j) {
      const int m = chain.joint_motions[j];
      if (!(m >= chain.segments[a].to && m < chain.segments[b].to) || checker.rowLevers()(r, j) > 0.0) continue;
      ++zero;
      // Turning joint j alone leaves the row where it was.
      Eigen::VectorXd q = Eigen::VectorXd::Constant(chain.numJoints(), 0.3);
      model.evaluate(ws, q, d, nullptr, false, true);
      const double before = ws.rows.value[r];
      q[j] += 1.7;
      model.evaluate(ws, q, d, nullptr, false, true);
      EXPECT_NEAR(ws.rows.value[r], before, 1e-12) << "row " << r << " joint " << j;
      moved += std::abs(ws.rows.value[r] - before) > 1e-12;
    }
  }
  EXPECT_GT(zero, 0) << "a DH chain has offsets along its joint axes";
  EXPECT_EQ(moved, 0);
}

}  // namespace
}  // namespace modsynth::plan
