// CoBRA task files read as tasks: the shipped samples, each tolerance projection met by
// a ball inside it (checked by sampling the ball against the projection's own
// definition), goal order, base placement, and one line naming file, line and key for
// what is refused.
#include <filesystem>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "modsynth/math/rotation.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::task {
namespace {

namespace fs = std::filesystem;

const fs::path kCobra = fs::path(MODSYNTH_SOURCE_DIR) / "data" / "cobra";

std::string task(const std::string& goals, const std::string& constraints = "[]", const std::string& obstacles = "[]") {
  return R"({"header": {"ID": "test/T", "version": "2022", "taskName": "T", "author": [], "affiliation": [],
  "email": [], "date": "2022-01-01", "timeStepSize": 0.02, "gravity": [0, 0, -9.8]},
 "obstacles": )" + obstacles + R"(,
 "constraints": )" + constraints + R"(,
 "goals": )" + goals + "}\n";
}

std::string goal(const std::string& id, const std::string& pose_extra, const std::string& type = "reach",
                 const std::string& nominal = "[[1,0,0,0.5],[0,1,0,0],[0,0,1,0.3],[0,0,0,1]]") {
  return R"({"ID": ")" + id + R"(", "type": ")" + type + R"(", "goalPose": {"nominal": )" + nominal + pose_extra + "}}";
}

std::string errorOf(const std::string& text) {
  try {
    readTaskText(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CobraTask, TheSamplesReadAsTheirGoalsAndConstraintsSay) {
  const TaskSpec p1 = readTaskFile((kCobra / "simple" / "PTP_1.json").string());
  ASSERT_TRUE(p1.cobra.has_value());
  EXPECT_EQ(p1.cobra->id, "simple/PTP_1");
  EXPECT_EQ(p1.name, "simple-PTP_1");
  EXPECT_EQ(p1.cobra->time_step, 0.01);
  EXPECT_EQ(p1.cobra->goal_ids, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(p1.catalog.name, "hebi-x");
  ASSERT_EQ(p1.targets.size(), 2u);
  EXPECT_TRUE(p1.targets[0].position.isApprox(Eigen::Vector3d(1, 1, 3)));
  EXPECT_DOUBLE_EQ(p1.targets[0].tolerance.position, 0.01);
  EXPECT_NEAR(p1.targets[0].tolerance.angle_deg, 0.1 * 180.0 / M_PI, 1e-12);
  ASSERT_TRUE(p1.targets[0].rpy_deg.has_value());
  EXPECT_TRUE(p1.targets[0].rpy_deg->isZero());
  EXPECT_TRUE(p1.base.position.isApprox(Eigen::Vector3d(1, 2, 3)));  // nominal, fixed
  EXPECT_FALSE(p1.base.region.has_value());

  const TaskSpec p3 = readTaskFile((kCobra / "simple" / "PTP_3.json").string(), {"dh"});
  EXPECT_EQ(p3.catalog.name, "dh");
  ASSERT_EQ(p3.obstacles.size(), 1u);
  const Obstacle& cnc = p3.obstacles[0];
  EXPECT_EQ(cnc.type, ObstacleType::Mesh);
  EXPECT_TRUE(cnc.scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  EXPECT_TRUE(cnc.center.isApprox(Eigen::Vector3d(-4.5, 0.25, -1)));
  // The mesh's file is found beside the task's ID: <package>/simple/PTP_3.json.
  EXPECT_EQ(fs::path(cnc.file).lexically_normal(), (kCobra / "assets" / "QUASER_MV205_v3_compressed.stl").lexically_normal());
  // The goal's rotation diag(-1, 1, -1) comes back from its rpy.
  const Eigen::Matrix3d R = math::rotationFromRpyDeg(*p3.targets[0].rpy_deg);
  EXPECT_TRUE(R.isApprox(Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix(), 1e-12));
}

TEST(CobraTask, RotationsComeBackFromTheirRpy) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix3d R = math::rotationFromRpy(Eigen::Vector3d(u(rng), 0.5 * u(rng), u(rng)));
    EXPECT_TRUE(math::rotationFromRpy(math::rpyFromRotation(R)).isApprox(R, 1e-12));
  }
  for (const double pitch : {M_PI / 2, -M_PI / 2}) {  // roll and yaw turn about one axis there
    const Eigen::Matrix3d R = math::rotationFromRpy(Eigen::Vector3d(0.3, pitch, -1.1));
    EXPECT_TRUE(math::rotationFromRpy(math::rpyFromRotation(R)).isApprox(R, 1e-9));
  }
}

// The ball a projection becomes lies inside the projection's own intervals: sampled
// points of the ball, projected as Timor projects them (offset in the nominal frame).
TEST(CobraTask, EveryToleranceBallLiesInsideItsIntervals) {
  const std::string nominal = "[[0,-1,0,0.5],[1,0,0,0],[0,0,1,0.3],[0,0,0,1]]";  // turned 90 degrees about z
  Eigen::Isometry3d N = Eigen::Isometry3d::Identity();
  N.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  N.translation() = Eigen::Vector3d(0.5, 0, 0.3);
  struct Case {
    std::string extra;
    std::function<bool(const Eigen::Vector3d&)> inside;  // a position in the nominal frame
    double radius;
  };
  const std::vector<Case> cases = {
      {R"(, "toleranceProjection": ["x", "y", "z"], "tolerance": [[0.01, 0.05], [-0.02, 0.02], [-0.1, 0.1]])",
       [](const Eigen::Vector3d& d) { return d.x() >= 0.01 && d.x() <= 0.05 && std::abs(d.y()) <= 0.02 && std::abs(d.z()) <= 0.1; },
       0.02},
      {R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.03]])", [](const Eigen::Vector3d& d) { return d.norm() <= 0.03; },
       0.03},
      {R"(, "toleranceProjection": ["r_cyl", "z"], "tolerance": [[0, 0.03], [0.0, 0.2]])",
       [](const Eigen::Vector3d& d) { return d.head<2>().norm() <= 0.03 && d.z() >= 0.0 && d.z() <= 0.2; }, 0.03},
      {R"(, "toleranceProjection": ["z", "r_sph"], "tolerance": [[0.02, 0.04], [0, 0.05]])",
       [](const Eigen::Vector3d& d) { return d.z() >= 0.02 && d.z() <= 0.04 && d.norm() <= 0.05; }, 0.01},
  };
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (const Case& c : cases) {
    const TaskSpec t = readTaskText(task("[" + goal("1", c.extra, "at", nominal) + "]"), "t.json");
    const Target& target = t.targets[0];
    EXPECT_NEAR(target.tolerance.position, c.radius, 1e-12) << c.extra;
    EXPECT_FALSE(target.rpy_deg.has_value()) << "no rotation tolerance: the orientation is free";
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Eigen::Vector3d world = target.position + (k == 0 ? 0.0 : 0.999999) * target.tolerance.position * dir;
      EXPECT_TRUE(c.inside(N.inverse() * world)) << c.extra << " at " << (N.inverse() * world).transpose();
    }
  }
  const TaskSpec t = readTaskText(
      task("[" + goal("1", R"(, "toleranceProjection": ["r_sph", "N_x", "N_y", "N_z"], "tolerance": [[0, 0.01], [-0.2, 0.1], [-3.2, 3.2], [-0.3, 0.3]])") + "]"),
      "t.json");
  EXPECT_NEAR(t.targets[0].tolerance.angle_deg, 0.1 * 180.0 / M_PI, 1e-12);  // N_y free, the others bound it
}

TEST(CobraTask, GoalOrderAndBasePlacementAreRead) {
  const std::string goals = "[" + goal("a", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])") + ", " +
                            goal("b", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])", "at") + ", " +
                            goal("c", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])") + "]";
  const std::string constraints = R"([{"type": "allGoalsFulfilledInOrder", "order": ["c", "a"]},
    {"type": "basePlacement", "pose": {"nominal": [[1,0,0,0.1],[0,1,0,0.2],[0,0,1,0],[0,0,0,1]],
      "toleranceProjection": ["x", "y", "Theta_R"], "tolerance": [[-0.05, 0.05], [0, 0.1], [0, 0.2]]}},
    {"type": "joint", "parts": ["q", "dq", "ddq", "tau"]}, {"type": "selfCollisionFree"}])";
  const TaskSpec t = readTaskText(task(goals, constraints), "t.json");
  EXPECT_EQ(t.cobra->goal_ids, (std::vector<std::string>{"c", "b", "a"}));
  ASSERT_TRUE(t.base.region.has_value());
  EXPECT_TRUE(t.base.region->first.isApprox(Eigen::Vector3d(0.05, 0.2, 0)));
  EXPECT_TRUE(t.base.region->second.isApprox(Eigen::Vector3d(0.15, 0.3, 0)));
}

TEST(CobraTask, APauseFollowsTheGoalBeforeIt) {
  const std::string goals = R"([{"ID": "p", "type": "pause", "duration": 0.5}, )" + goal("a", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])") +
                            R"(, {"ID": "q", "type": "pause", "duration": 2}])";
  const TaskSpec t = readTaskText(task(goals), "t.json");
  EXPECT_EQ(t.targets.size(), 1u);
  ASSERT_EQ(t.cobra->pauses.size(), 2u);
  EXPECT_EQ(t.cobra->pauses[0].id, "p");
  EXPECT_EQ(t.cobra->pauses[0].after, -1);
  EXPECT_EQ(t.cobra->pauses[1].after, 0);
  EXPECT_EQ(t.cobra->pauses[1].duration, 2.0);
  EXPECT_NE(errorOf(task(R"([{"ID": "p", "type": "pause", "duration": 1}])")).find("at least one at or reach goal"),
            std::string::npos);
}

const std::string kBall = R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])";

TEST(CobraTask, AReturnIsItsGoalsPoseInItsGoalsJointState) {
  const std::string far = "[[1,0,0,0.2],[0,1,0,0.4],[0,0,1,0.3],[0,0,0,1]]";
  const TaskSpec t = readTaskText(task("[" + goal("a", kBall) + ", " + goal("b", kBall, "reach", far) +
                                       R"(, {"ID": "r", "type": "returnTo", "returnToGoal": "b"},
                                           {"ID": "s", "type": "returnTo"}])"),
                                  "t.json");
  ASSERT_EQ(t.targets.size(), 4u);
  EXPECT_EQ(t.cobra->goal_ids, (std::vector<std::string>{"a", "b", "r", "s"}));
  EXPECT_TRUE(t.targets[2].position.isApprox(t.targets[1].position));
  EXPECT_TRUE(t.targets[3].position.isApprox(t.targets[0].position));  // the start: the first target
  ASSERT_EQ(t.cobra->returns.size(), 2u);
  EXPECT_EQ(t.cobra->returns[0].target, 2);
  EXPECT_EQ(t.cobra->returns[0].to, 1);
  EXPECT_EQ(t.cobra->returns[1].target, 3);
  EXPECT_EQ(t.cobra->returns[1].to, 0);
}

TEST(CobraTask, ObstaclesKeepTheirWorldPoses) {
  const std::string obstacles = R"([{"ID": "1", "collision": [
      {"type": "box", "pose": [[0,-1,0,1],[1,0,0,2],[0,0,1,3],[0,0,0,1]], "parameters": {"x": 0.1, "y": 0.2, "z": 0.3}},
      {"type": "cylinder", "pose": [[1,0,0,0],[0,1,0,0],[0,0,1,0.5],[0,0,0,1]], "parameters": {"r": 0.05, "z": 0.4}},
      {"type": "sphere", "pose": [[1,0,0,0.3],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "parameters": {"r": 0.07}}]},
    {"ID": "2", "collision": {"type": "empty", "parameters": {}}}])";
  const TaskSpec t = readTaskText(
      task("[" + goal("1", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0, 0.01]])") + "]", "[]", obstacles), "t.json");
  ASSERT_EQ(t.obstacles.size(), 3u);
  EXPECT_EQ(t.obstacles[0].type, ObstacleType::Box);
  EXPECT_TRUE(t.obstacles[0].size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(t.obstacles[0].rpy_deg.isApprox(Eigen::Vector3d(0, 0, 90)));
  EXPECT_EQ(t.obstacles[1].type, ObstacleType::Cylinder);
  EXPECT_DOUBLE_EQ(t.obstacles[1].length, 0.4);
  EXPECT_EQ(t.obstacles[2].type, ObstacleType::Sphere);
  EXPECT_TRUE(t.obstacles[2].center.isApprox(Eigen::Vector3d(0.3, 0, 0)));
}

struct BadCobra {
  const char* name;
  std::string text;
  const char* where;
  const char* key;
  const char* message;
};

class CobraTaskRefuses : public ::testing::TestWithParam<BadCobra> {};

TEST_P(CobraTaskRefuses, WithOneLineNamingFileLineAndKey) {
  const BadCobra& c = GetParam();
  const std::string e = errorOf(c.text);
  EXPECT_NE(e.find(c.where), std::string::npos) << e;
  EXPECT_NE(e.find(c.key), std::string::npos) << e;
  EXPECT_NE(e.find(c.message), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CobraTaskRefuses,
    ::testing::Values(
        BadCobra{"NoGoals", task("[]"), "t.json:5:", "goals", "expected at least one goal"},
        BadCobra{"FollowGoal", task(R"([{"ID": "1", "type": "follow", "trajectory": {"pose": []}}])"), "t.json:5:",
                 "goals[0].type", "goals of type 'follow' are not supported yet"},
        BadCobra{"ReturnToALaterGoal",
                 task(R"([{"ID": "r", "type": "returnTo", "returnToGoal": "1"}, )" + goal("1", kBall) + "]"),
                 "t.json:5:", "goals[0].returnToGoal", "expected the ID of an at or reach goal before it, got '1'"},
        BadCobra{"ReturnToTheStartFirst", task(R"([{"ID": "r", "type": "returnTo"}, )" + goal("1", kBall) + "]"),
                 "t.json:5:", "goals[0].type", "expected an at or reach goal before a return to the start"},
        BadCobra{"ShellTolerance", task("[" + goal("1", R"(, "toleranceProjection": ["r_sph"], "tolerance": [[0.01, 0.02]])") + "]"),
                 "t.json:5:", "goals[0].goalPose.tolerance[0]", "leaves out the nominal position"},
        BadCobra{"WedgeTolerance",
                 task("[" + goal("1", R"(, "toleranceProjection": ["r_sph", "phi_sph"], "tolerance": [[0, 0.02], [0, 1]])") + "]"),
                 "t.json:5:", "goals[0].goalPose.tolerance[1]", "a phi_sph interval narrower than"},
        BadCobra{"OrientationOnly", task("[" + goal("1", R"(, "toleranceProjection": ["Theta_R"], "tolerance": [[0, 0.1]])") + "]"),
                 "t.json:5:", "goals[0].goalPose", "expected a position tolerance"},
        BadCobra{"NotARotation", task("[" + goal("1", kBall, "reach", "[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]") + "]"),
                 "t.json:5:", "goals[0].goalPose.nominal", "expected a rotation"},
        BadCobra{"UnknownConstraint", task("[" + goal("1", kBall) + "]", R"([{"type": "endEffector", "v_max": 1}])"),
                 "t.json:4:", "constraints[0].type", "constraint type 'endEffector' is not supported"},
        BadCobra{"OrderOfAnUnknownGoal",
                 task("[" + goal("1", kBall) + "]", R"([{"type": "allGoalsFulfilledInOrder", "order": ["1", "9"]}])"),
                 "t.json:4:", "constraints[0].order[1]", "no goal has the ID '9'"},
        BadCobra{"DuplicateGoal", task("[" + goal("1", kBall) + ", " + goal("1", kBall) + "]"), "t.json:5:", "goals[1].ID",
                 "duplicate goal ID '1'"},
        BadCobra{"UnknownGeometry",
                 task("[" + goal("1", kBall) + "]", "[]", R"([{"ID": "1", "collision": {"type": "cone", "parameters": {}}}])"),
                 "t.json:3:", "obstacles[0].collision.type", "unknown geometry type 'cone'"},
        BadCobra{"MissingMesh",
                 task("[" + goal("1", kBall) + "]", "[]",
                      R"([{"ID": "1", "collision": {"type": "mesh", "parameters": {"file": "nothing.stl"}}}])"),
                 "t.json:3:", "obstacles[0].collision.parameters.file", "does not exist"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CobraTask, ACatalogFlagIsForCobraTasksOnly) {
  const std::string yaml = "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n";
  try {
    readTaskText(yaml, "t.yaml", {"hebi-x"});
    FAIL() << "accepted --catalog for a modsynth task";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("names its own catalog"), std::string::npos) << e.what();
  }
  EXPECT_EQ(errorOf(task("[" + goal("1", kBall) + "]")), "(no error)");
  try {
    readTaskText(task("[" + goal("1", kBall) + "]"), "t.json", {"no-such-catalog"});
    FAIL() << "accepted an unknown catalog";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--catalog: unknown catalog 'no-such-catalog'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace modsynth::task
