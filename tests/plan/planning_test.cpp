// Motion checking and planning on a 2-DoF dh arm next to a sphere; every planned path
// is re-checked independently from the written URDF (urdfdom + FCL).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "modsynth/plan/segment_planner.hpp"
#include "modsynth/plan/trajectory_planner.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/urdf/urdf_model.hpp"
#include "modsynth/urdf/urdf_writer.hpp"
#include "modsynth/verify/design_check.hpp"

namespace modsynth::plan {
namespace {

// Link 1 sweeps the horizontal plane at z = 0.055; a sphere sits in its way at +y.
const char* kTask = R"(format: 1
catalog: dh
robot: {modules: [dh-module, dh-module]}
targets:
  - position: [0.5, 0, 0.055]
obstacles:
  - {type: sphere, center: [0.0, 0.45, 0.055], radius: 0.1}
)";

struct Fixture {
  task::TaskSpec task = task::readTaskText(kTask, "plan.yaml");
  model::Chain chain = model::buildChain(task.catalog, task.robot.modules, model::ChainOptions{});
  scene::Scene scene{task};
  constraints::WaypointModel model{chain, task, scene, zeroMargin()};
  Eigen::VectorXd d = (Eigen::VectorXd(3) << 0.3, 0.0, 0.2).finished();  // planar: r1, twist 0, r2
  static constraints::Margins zeroMargin() {
    constraints::Margins m;
    m.clearance = 0.0;
    return m;
  }
};

TEST(MotionChecker, StraightMotionThroughTheSphereIsRefusedAndDenseSamplingAgrees) {
  Fixture f;
  const MotionChecker checker(f.model, f.d);
  const Eigen::Vector2d qa(0.0, 0.0), qb(M_PI, 0.0);  // sweeps through +y
  ASSERT_TRUE(checker.valid(qa));
  ASSERT_TRUE(checker.valid(qb));
  EXPECT_FALSE(checker.motionValid(qa, qb));
  bool hit = false;
  for (int s = 0; s <= 1000; ++s) hit = hit || !checker.valid(qa + (qb - qa) * (s / 1000.0));
  EXPECT_TRUE(hit);
  // The other way round (through -y) is clear, and dense sampling finds no collision.
  const Eigen::Vector2d qc(-M_PI, 0.0);
  EXPECT_TRUE(checker.motionValid(qa, qc));
  for (int s = 0; s <= 1000; ++s) EXPECT_TRUE(checker.valid(qa + (qc - qa) * (s / 1000.0), true));
}

// Joint 1 alone turns the planar arm's tool on a circle of radius r1 + r2 = 0.5 m: 16
// samples per edge give 16 chords of 2 R sin(theta / 32).
TEST(MotionChecker, ToolPathLengthIsTheChordsOfTheToolCircle) {
  Fixture f;
  const MotionChecker checker(f.model, f.d);
  const Eigen::Vector2d qa(0.0, 0.0), qb(-M_PI / 2.0, 0.0);
  const double chords = 16 * 2.0 * 0.5 * std::sin(M_PI / 2.0 / 32.0);
  EXPECT_NEAR(checker.toolPathLength({qa, qb}), chords, 1e-9);
  EXPECT_NEAR(checker.toolPathLength({qa, qb, qb}), chords, 1e-9);  // a still edge adds nothing
  EXPECT_NEAR(checker.toolPathLength({qa, qb, qa}), 2.0 * chords, 1e-9);
  EXPECT_NEAR(checker.toolPathLength({qa, qb}, 4000), 0.5 * M_PI / 2.0, 1e-6);  // the arc
}

TEST(SegmentPlanner, GoesAroundTheSphereAndTheUrdfAgrees) {
  Fixture f;
  const MotionChecker checker(f.model, f.d);
  const Eigen::Vector2d qa(0.0, 0.0), qb(2.0, 0.5);  // straight motion hits the sphere
  ASSERT_FALSE(checker.motionValid(qa, qb));
  PlanOptions options;
  const SegmentPlan plan = planSegment(checker, qa, qb, {}, options, run::Termination(), 1);
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  EXPECT_EQ(plan.path.front(), Eigen::VectorXd(qa));
  // The end is qb or a 2 pi wrap of it: the same pose.
  const Eigen::VectorXd wrap = (plan.path.back() - Eigen::VectorXd(qb)) / (2.0 * M_PI);
  EXPECT_TRUE(((wrap.array() - wrap.array().round()).abs() < 1e-9).all()) << plan.path.back().transpose();
  // Independent check: the URDF's capsules along the whole path, with FCL.
  urdf::UrdfOptions uo;
  uo.clearance = f.task.clearance;
  const verify::DesignChecker independent(f.task, f.scene, urdf::readUrdf(urdf::urdfText(f.chain, f.d, uo)),
                                          f.chain.modules, urdf::kToolLink);
  EXPECT_GE(independent.trajectoryClearance(plan.path), -1e-5);
}

// A path straight through the sphere: the check reports its deepest point (what dense
// sampling of the URDF's clearance finds), not the first penetration.
TEST(DesignChecker, TrajectoryClearanceOfACollidingPathIsItsDeepestPoint) {
  Fixture f;
  urdf::UrdfOptions uo;
  uo.clearance = f.task.clearance;
  const verify::DesignChecker independent(f.task, f.scene, urdf::readUrdf(urdf::urdfText(f.chain, f.d, uo)),
                                          f.chain.modules, urdf::kToolLink);
  const Eigen::Vector2d qa(0.0, 0.0), qb(M_PI, 0.0);
  double deepest = 0.0;
  for (int s = 0; s <= 4000; ++s)
    deepest = std::min(deepest, independent.check(qa + (qb - qa) * (s / 4000.0), nullptr).min_clearance);
  ASSERT_LT(deepest, -0.05);  // link 1 passes through the sphere's centre
  EXPECT_NEAR(independent.trajectoryClearance({qa, qb}), deepest, 2e-3);
}

TEST(SegmentPlanner, InvalidGoalIsReportedAsSuch) {
  Fixture f;
  const MotionChecker checker(f.model, f.d);
  const Eigen::Vector2d qa(0.0, 0.0), inside(M_PI / 2, 0.0);  // link 1 through the sphere centre
  const SegmentPlan plan = planSegment(checker, qa, inside, {}, PlanOptions{}, run::Termination(), 1);
  EXPECT_EQ(plan.status, SegmentStatus::InvalidGoal);
  EXPECT_FALSE(plan.ok());
}

// A probe (stop_at_failure) plans nothing after the first failed segment; the segments
// it does plan are those of the whole plan (the same random streams).
TEST(TrajectoryPlanner, AProbeStopsAtTheFirstFailedSegment) {
  Fixture f;
  // Segment 0 ends inside the sphere, segment 1 starts there; segment 2 is a clear move.
  const Eigen::Vector2d qa(0.0, 0.0), inside(M_PI / 2, 0.0), qc(-0.5, 0.2), qd(-1.0, 0.4);
  const MotionChecker checker(f.model, f.d);
  ASSERT_FALSE(checker.valid(inside));
  ASSERT_TRUE(checker.motionValid(qc, qd));
  const WaypointPath path{&f.chain, f.d, {qa, inside, qc, qd}, {0, 1, 2, 3}};
  const PlanOptions options;
  const PlannedTrajectory whole = planTrajectory(f.task, f.scene, path, options, run::Termination(), 1, 7);
  ASSERT_EQ(whole.segments.size(), 3u);
  EXPECT_EQ(whole.segments[0].status, SegmentStatus::InvalidGoal);
  EXPECT_EQ(whole.segments[1].status, SegmentStatus::InvalidStart);
  EXPECT_TRUE(whole.segments[2].ok());
  const PlannedTrajectory probe = planTrajectory(f.task, f.scene, path, options, run::Termination(), 1, 7, true);
  ASSERT_EQ(probe.segments.size(), 3u);
  EXPECT_EQ(probe.segments[0].status, SegmentStatus::InvalidGoal);
  for (int i : {1, 2}) {
    EXPECT_EQ(probe.segments[i].status, SegmentStatus::Failed);
    EXPECT_EQ(probe.segments[i].states_checked, 0);
    EXPECT_FALSE(probe.segments[i].stopped);
  }
  // A path that plans: the probe is the whole plan.
  const WaypointPath clear{&f.chain, f.d, {qa, Eigen::Vector2d(2.0, 0.5), qc}, {0, 1, 2}};
  const PlannedTrajectory full = planTrajectory(f.task, f.scene, clear, options, run::Termination(), 1, 7);
  const PlannedTrajectory passed = planTrajectory(f.task, f.scene, clear, options, run::Termination(), 1, 7, true);
  ASSERT_TRUE(full.ok());
  ASSERT_TRUE(passed.ok());
  ASSERT_EQ(passed.states.size(), full.states.size());
  for (std::size_t i = 0; i < full.states.size(); ++i) EXPECT_EQ(passed.states[i], full.states[i]);
}

}  // namespace
}  // namespace modsynth::plan
