// The task reader: defaults, and one test per class of bad input, each checking that
// the one-line message names the file, the line (and column) and the key.
#include "modsynth/task/task_reader.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/joint_range.hpp"
#include "modsynth/task/catalog_reader.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"

namespace modsynth::task {
namespace {

const char* kMinimal = R"(format: 1
catalog: dh
robot:
  dof: {min: 2, max: 3}
targets:
  - position: [0.4, 0.1, 0.3]
)";

TEST(TaskReader, MinimalTaskGetsTheSpecDefaults) {
  const TaskSpec t = readTaskText(kMinimal, "dir/minimal.yaml");
  EXPECT_EQ(t.name, "minimal");
  EXPECT_EQ(t.catalog.name, "dh");
  ASSERT_TRUE(t.robot.dof.has_value());
  EXPECT_EQ(t.robot.dof->min, 2);
  EXPECT_EQ(t.robot.dof->max, 3);
  EXPECT_EQ(t.link_length.min, 0.0);
  EXPECT_EQ(t.link_length.max, 1.0);
  EXPECT_EQ(t.clearance, 0.02);
  EXPECT_EQ(t.payload, 0.0);
  EXPECT_EQ(t.gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(t.waypoints_per_target, 4);
  EXPECT_EQ(t.objective.path, 500.0);
  EXPECT_EQ(t.objective.joints, 200.0);
  EXPECT_EQ(t.objective.torque, 20.0);
  EXPECT_EQ(t.objective.length, 1.0);
  EXPECT_EQ(t.solver.seeds, 8);
  EXPECT_EQ(t.solver.time_limit, 60.0);
  EXPECT_EQ(t.solver.rng_seed, 1u);
  EXPECT_EQ(t.solver.threads, 0);
  EXPECT_EQ(t.solver.keep, 1);
  EXPECT_EQ(t.on_infeasible, OnInfeasible::Report);
  ASSERT_EQ(t.targets.size(), 1u);
  EXPECT_EQ(t.targets[0].tolerance.position, 0.001);
  EXPECT_EQ(t.targets[0].tolerance.angle_deg, 1.0);
  EXPECT_FALSE(t.base.region.has_value());
  EXPECT_FALSE(t.robot.eliminate);
  EXPECT_FALSE(model::isLimited(t.robot.joint_limits));
}

TEST(TaskReader, FullHebiTaskReadsEveryKey) {
  const char* text = R"(format: 1
name: everything
catalog: hebi-x
robot:
  modules: [X5-9, link, X5-4, link, end-effector]
  joint_limits: {min: -2.0, max: 2.5}
  max_carried_mass: {X5-9: 1.5}
link_length: {min: 0.05, max: 0.5}
base:
  rpy_deg: [0, 0, 90]
  region: {min: [-0.1, -0.1, 0], max: [0.1, 0.1, 0]}
targets:
  - position: [0.4, 0.1, 0.3]
    tip_axis: [0, 0, -2]
    tolerance: {position: 0.002, angle_deg: 2}
  - position: [0.3, 0.1, 0.3]
    rpy_deg: [180, 0, 0]
obstacles:
  - {type: sphere, center: [0.3, 0.0, 0.2], radius: 0.1}
  - {type: box, center: [0.0, 0.5, 0.2], size: [0.2, 0.2, 0.4], rpy_deg: [0, 0, 30]}
  - {type: ground, z: -0.1}
clearance: 0.03
payload: 0.2
gravity: [0, 0, -9.8]
waypoints_per_target: 2
objective: {path: 1, joints: 2, torque: 3, length: 4}
solver: {seeds: 3, time_limit: 5, rng_seed: 42, threads: 2, keep: 4, rank: effort, search: genetic}
on_infeasible: multi-design
)";
  const TaskSpec t = readTaskText(text, "everything.yaml");
  EXPECT_EQ(t.name, "everything");
  EXPECT_EQ(t.robot.modules.size(), 5u);
  EXPECT_EQ(t.robot.joint_limits.min, -2.0);
  EXPECT_EQ(t.robot.joint_limits.max, 2.5);
  EXPECT_EQ(t.robot.max_carried_mass.at("X5-9"), 1.5);
  ASSERT_TRUE(t.targets[0].tip_axis.has_value());
  EXPECT_NEAR(t.targets[0].tip_axis->z(), -1.0, 1e-15);  // normalized
  EXPECT_EQ(t.targets[0].tolerance.position, 0.002);
  ASSERT_TRUE(t.targets[1].rpy_deg.has_value());
  ASSERT_EQ(t.obstacles.size(), 3u);
  EXPECT_EQ(t.obstacles[1].type, ObstacleType::Box);
  EXPECT_EQ(t.obstacles[2].z, -0.1);
  ASSERT_TRUE(t.base.region.has_value());
  EXPECT_EQ(t.base.region->second.x(), 0.1);
  EXPECT_EQ(t.solver.rng_seed, 42u);
  EXPECT_EQ(t.solver.keep, 4);
  EXPECT_EQ(t.solver.rank, SolverSettings::Rank::Effort);
  EXPECT_EQ(t.solver.search, SolverSettings::Search::Genetic);
  EXPECT_EQ(t.on_infeasible, OnInfeasible::MultiDesign);
  EXPECT_EQ(t.objective.length, 4.0);
}

struct BadInput {
  const char* name;
  const char* yaml;
  const char* expected_prefix;  // file:line:col
  const char* expected_key;     // the key path the message must name
  const char* expected_words;   // what was expected
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, MessageNamesFileLineAndKey) {
  const BadInput& b = GetParam();
  try {
    readTaskText(b.yaml, "bad.yaml");
    FAIL() << "accepted bad input " << b.name;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(b.expected_prefix, 0), 0u) << msg;
    if (*b.expected_key != '\0') {  // a syntax error has no key
      EXPECT_NE(msg.find(std::string(": ") + b.expected_key + ": "), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(b.expected_words), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
  }
}

// clang-format off
const BadInput kBadInputs[] = {
  {"YamlSyntax", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}\n", "bad.yaml:4:", "", "YAML syntax error"},
  {"MissingTargets", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\n", "bad.yaml:1:1", "(document)",
   "missing required key 'targets'"},
  {"MissingPosition", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - tip_axis: [0, 0, 1]\n",
   "bad.yaml:5:5", "targets[0]", "missing required key 'position'"},
  {"WrongType", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\nclearance: thick\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:12", "clearance", "expected a number, got 'thick'"},
  {"WrongLength", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n  - position: [0, 1]\n",
   "bad.yaml:6:15", "targets[1].position", "expected 3 numbers, got 2"},
  {"NotANumber", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, .nan, 1]\n",
   "bad.yaml:5:19", "targets[0].position[1]", "expected a finite number"},
  {"Infinite", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\npayload: .inf\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:10", "payload", "expected a finite number"},
  {"NegativeRadius", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: sphere, center: [1, 0, 0], radius: -0.1}\n",
   "bad.yaml:7:47", "obstacles[0].radius", "expected a number from 0 to 10000"},
  {"NegativeTolerance", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n    tolerance: {position: -0.001}\n",
   "bad.yaml:6:27", "targets[0].tolerance.position", "expected a number > 0"},
  {"NegativeLimit", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\nlink_length: {min: -1, max: 1}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:20", "link_length.min", "expected a number from 0 to 100"},
  {"MinAboveMax", "format: 1\ncatalog: dh\nrobot: {dof: {min: 4, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:14", "robot.dof", "min > max"},
  {"UnknownModule", "format: 1\ncatalog: hebi-x\nrobot:\n  modules: [X5-9, link, X9-9]\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:25", "robot.modules[2]", "unknown module 'X9-9' in catalog 'hebi-x'"},
  {"UnknownCatalog", "format: 1\ncatalog: lego\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:2:10", "catalog", "unknown catalog 'lego'"},
  {"UnknownKey", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n    tolerence: {position: 0.01}\n",
   "bad.yaml:6:5", "targets[0].tolerence", "unknown key"},
  {"TipAxisAndRpy", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n    tip_axis: [0, 0, 1]\n    rpy_deg: [0, 0, 0]\n",
   "bad.yaml:5:5", "targets[0]", "at most one of 'tip_axis' or 'rpy_deg'"},
  {"FormatVersion", "format: 2\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:1:9", "format", "unsupported format version 2, expected 1"},
  {"EmptyTargets", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets: []\n",
   "bad.yaml:4:10", "targets", "expected at least one target"},
  {"BothModulesAndDof", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}, modules: [dh-module]}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:8", "robot", "exactly one of 'modules' or 'dof'"},
  {"EndEffectorNotLast", "format: 1\ncatalog: hebi-x\nrobot:\n  modules: [X5-9, end-effector, link]\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:12", "robot.modules", "must be the last module"},
  {"ModulesThatDoNotMount", "format: 1\ncatalog: hebi-x\nrobot:\n  modules: [X5-9, X5-4, link, end-effector]\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:19", "robot.modules[1]", "does not mount on 'X5-9'"},
  {"EliminateNotTrueOrFalse", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}, eliminate: maybe}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:43", "robot.eliminate", "expected true or false, got 'maybe'"},
  {"DuplicateKey", "format: 1\ncatalog: dh\nclearance: 0.1\nclearance: 0.2\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:1", "clearance", "duplicate key"},
  {"HalfspaceWithoutNormal", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: halfspace, point: [0, 0, 2], normal: [0, 0, 0]}\n",
   "bad.yaml:7:49", "obstacles[0].normal", "expected a non-zero normal"},
  {"UnknownTorqueLimit", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nplanning: {torque_limit: strong}\n",
   "bad.yaml:6:26", "planning.torque_limit", "expected continuous or peak, got 'strong'"},
  {"UnknownObstacleType", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: cone}\n",
   "bad.yaml:7:12", "obstacles[0].type", "unknown obstacle type 'cone'"},
  {"ObstacleKeyOfAnotherType", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: sphere, center: [0, 0, 0], radius: 1, size: [1, 1, 1]}\n",
   "bad.yaml:7:50", "obstacles[0].size", "unknown key"},
  {"StockOfUnknownModule", "format: 1\ncatalog: hebi-x\nrobot:\n  dof: {min: 2, max: 3}\n  stock: {X5-9: 2, X7-1: 1}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:5:20", "robot.stock.X7-1", "unknown module 'X7-1'"},
  {"JointLimitsMinAboveMax", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}, joint_limits: {min: 1, max: -1}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:46", "robot.joint_limits", "expected max - min > 0.0002 rad"},
  {"JointLimitsBeyondTwoTurns", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}, joint_limits: {min: -1, max: 9}}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:61", "robot.joint_limits.max", "expected a number from -6.28319 to 6.28319, got 9"},
  {"ToleranceAsANumber", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n    tolerance: 0.005\n",
   "bad.yaml:6:16", "targets[0].tolerance", "expected a map of position, angle_deg, got a scalar"},
  {"JointLimitsOfAString", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}, joint_limits: wide}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:3:46", "robot.joint_limits", "expected a map"},
  {"CarriedMassOfUnknownModule", "format: 1\ncatalog: hebi-x\nrobot:\n  dof: {min: 2, max: 3}\n  max_carried_mass: {X7-1: 1}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:5:22", "robot.max_carried_mass.X7-1", "unknown module 'X7-1'"},
  {"CarriedMassNegative", "format: 1\ncatalog: hebi-x\nrobot:\n  dof: {min: 2, max: 3}\n  max_carried_mass: {X5-4: -0.5}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:5:28", "robot.max_carried_mass.X5-4", "expected a number from 0 to 10000, got -0.5"},
  {"CarriedMassOfADhModule", "format: 1\ncatalog: dh\nrobot:\n  dof: {min: 2, max: 3}\n  max_carried_mass: {dh-module: 1}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:5:22", "robot.max_carried_mass.dh-module", "a dh module has no mass to carry"},
  {"CarriedMassNoLinkLengthMeets", "format: 1\ncatalog: hebi-x\nlink_length: {min: 0.1, max: 0.3}\nrobot:\n  modules: [X5-9, link, X5-4, link, end-effector]\n  max_carried_mass: {X5-9: 0.6}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:6:21", "robot.max_carried_mass", "module 1 (X5-9) carries at least 0.863 kg, more than its 0.6 kg max_carried_mass"},
  {"RankUnknown", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {rank: mass}\n",
   "bad.yaml:6:16", "solver.rank", "expected objective or effort, got 'mass'"},
  {"SearchUnknown", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {search: annealing}\n",
   "bad.yaml:6:18", "solver.search", "expected auto, race or genetic, got 'annealing'"},
  {"KeepZero", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {keep: 0}\n",
   "bad.yaml:6:16", "solver.keep", "expected an integer from 1 to 16"},
  {"MissingMesh", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: mesh, file: no-such-chassis.stl}\n",
   "bad.yaml:7:24", "obstacles[0].file", "no-such-chassis.stl does not exist"},
  {"BadOnInfeasible", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\non_infeasible: give-up\n",
   "bad.yaml:6:16", "on_infeasible", "expected report, max-subtask or multi-design"},
  {"ZeroSeeds", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {seeds: 0}\n",
   "bad.yaml:6:17", "solver.seeds", "expected an integer from 1 to 100000"},
  // Reproducers of the robustness issue: each was accepted or misreported before.
  {"EmptyValueOnTheLastLine", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n",
   "bad.yaml:4:1", "targets", "expected a list, got nothing"},
  {"QuotedNumber", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: ['1', 0, 0]\n",
   "bad.yaml:5:16", "targets[0].position[0]", "expected a number, got the string '1'"},
  {"StrTaggedNumber", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, !!str 5, 0]\n",
   "bad.yaml:5:19", "targets[0].position[1]", "expected a number, got the string '5'"},
  {"SeedBeyond64Bits", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {rng_seed: 18446744073709551616}\n",
   "bad.yaml:6:20", "solver.rng_seed", "expected an integer from 0 to 18446744073709551615"},
  {"NulInMeshPath", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: mesh, file: \"cube.stl\\0x\"}\n",
   "bad.yaml:7:24", "obstacles[0].file", "without NUL characters"},
  {"DeviceAsMesh", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nobstacles:\n  - {type: mesh, file: /dev/null}\n",
   "bad.yaml:7:24", "obstacles[0].file", "is not a regular file"},
  {"HugeLinkLength", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\nlink_length: {min: 0, max: 1e300}\ntargets:\n  - position: [0, 0, 1]\n",
   "bad.yaml:4:28", "link_length.max", "expected a number from 0 to 100"},
  {"TargetFarBeyondAnyArm", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [1e308, 0, 0]\n",
   "bad.yaml:5:15", "targets[0].position", "expected 3 numbers from -10000 to 10000"},
  {"TooManyWaypoints", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nwaypoints_per_target: 1000000000\n",
   "bad.yaml:6:23", "waypoints_per_target", "expected an integer from 0 to 200"},
  {"TooManyThreads", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {threads: 1000000000}\n",
   "bad.yaml:6:19", "solver.threads", "expected an integer from 0 to 256"},
  {"TooManySeeds", "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\nsolver: {seeds: 10000000}\n",
   "bad.yaml:6:17", "solver.seeds", "expected an integer from 1 to 100000"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(EveryClass, BadInputs, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& param) { return std::string(param.param.name); });

TEST(TaskReader, DeepNestingIsNamedAsSuch) {
  const std::string deep = "format: 1\ntargets: " + std::string(20000, '[') + std::string(20000, ']') + "\n";
  try {
    readTaskText(deep, "deep.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
  }
}

TEST(TaskReader, AHugeTipAxisIsNormalizedWithoutOverflow) {
  const TaskSpec t = readTaskText("format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n"
                                  "  - {position: [0, 0, 1], tip_axis: [1e200, 1e200, 0]}\n",
                                  "t.yaml");
  ASSERT_TRUE(t.targets[0].tip_axis.has_value());
  EXPECT_NEAR(t.targets[0].tip_axis->x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(t.targets[0].tip_axis->y(), std::sqrt(0.5), 1e-15);
}

TEST(TaskReader, SeedsUseAllSixtyFourBits) {
  const TaskSpec t = readTaskText("format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n"
                                  "  - position: [0, 0, 1]\nsolver: {rng_seed: 18446744073709551615}\n",
                                  "t.yaml");
  EXPECT_EQ(t.solver.rng_seed, 18446744073709551615ull);
}

TEST(TaskReader, MissingFileIsAnInputError) {
  EXPECT_THROW(readTaskFile("/nonexistent/task.yaml"), InputError);
}

TEST(TaskReader, EveryShippedTaskIsValid) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(MODSYNTH_SOURCE_DIR "/data/tasks")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(readTaskFile(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 20);  // data/tasks and data/tasks/paper
}

TEST(TaskReader, CatalogFileRelativeToTheTask) {
  const auto dir = std::filesystem::temp_directory_path() / "modsynth_catalog_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "kit.yaml") << "format: 1\nname: kit\nmodules:\n"
                                     "  - {name: m, type: dh-module, offset: 0.1, twist: {min: 0, max: 1}}\n";
  std::ofstream(dir / "task.yaml") << "format: 1\ncatalog: kit.yaml\nrobot: {modules: [m, m]}\n"
                                      "targets:\n  - position: [0, 0, 1]\n";
  const TaskSpec t = readTaskFile((dir / "task.yaml").string());
  EXPECT_EQ(t.catalog.name, "kit");
  EXPECT_EQ(t.catalog.modules[0].offset, 0.1);
  std::filesystem::remove_all(dir);
}

// Catalog figures are bounded when read (a product of them cannot overflow), and a task
// file is refused by its size before it is parsed.
TEST(TaskReader, CatalogFiguresOutOfRangeAreRefusedAtTheirKey) {
  const std::string head = "format: 1\nname: kit\nmodules:\n";
  auto refusal = [&](const std::string& module) {
    try {
      (void)readCatalog(head + "  - " + module + "\n", "kit.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("{name: m, type: dh-module, offset: 0.1, twist: {min: 0, max: 1}, max_acceleration: 1e-12}")
                .find("kit.yaml:4:"), std::string::npos);
  EXPECT_NE(refusal("{name: m, type: dh-module, offset: 0.1, twist: {min: 0, max: 1}, max_speed: 1e-9}")
                .find("max_speed: expected a number from 0.01 to 1000"), std::string::npos);
  EXPECT_NE(refusal("{name: m, type: dh-module, offset: 0.1, twist: {min: 0, max: 1}, box: {size: [1e300, 1, 1]}}")
                .find("box.size"), std::string::npos);
  EXPECT_NE(refusal("{name: m, type: actuator, offset: 0.1, mass: 1, continuous_torque: 1, peak_torque: 2, "
                    "max_speed: 1, inertia: [1e300, 1, 1, 0, 0, 0]}").find("inertia"), std::string::npos);
  EXPECT_NE(refusal("{name: m, type: bracket, mass: 1, xyz: [0, 0, 0.1], hrdf: 'X5\" evil=\"1'}")
                .find("expected an HRDF type name"), std::string::npos);
  EXPECT_EQ(refusal("{name: m, type: bracket, mass: 1, xyz: [0, 0, 0.1], hrdf: X5LightLeft}"), "accepted");
}

TEST(TaskReader, StringsMustBeValidUtf8) {
  auto named = [](const std::string& name) {
    try {
      return readTaskText("format: 1\nname: \"" + name + "\"\ncatalog: dh\nrobot: {dof: {min: 1, max: 2}}\n"
                          "targets:\n  - position: [0.3, 0, 0.2]\n", "t.yaml").name;
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(named("caf\xc3\xa9 \xf0\x9d\x84\x9e"), "caf\xc3\xa9 \xf0\x9d\x84\x9e");  // 2- and 4-byte forms
  for (const std::string bad : {"\xff", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82", "a\x80"})
    EXPECT_NE(named(bad).find("t.yaml:2:7: name: expected a string of valid UTF-8 text"), std::string::npos) << named(bad);
}

TEST(TaskReader, AFileIsCheckedBeforeItIsRead) {
  const auto dir = std::filesystem::temp_directory_path() / ("modsynth_read_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "big.yaml") << std::string(FileLimits::task + 1, ' ');
  EXPECT_THROW((void)readTaskFile((dir / "big.yaml").string()), InputError);
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0644), 0);
  try {  // refused at once, without waiting for a writer
    (void)readTaskFile((dir / "fifo.yaml").string());
    ADD_FAILURE() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  std::filesystem::create_symlink(dir / "big.yaml", dir / "link.yaml");
  EXPECT_THROW((void)readFolderFile(dir.string(), "link.yaml", "file", 100), InputError);  // no link in a result folder
  EXPECT_THROW((void)readFolderFile(dir.string(), "../etc/passwd", "file", 100), InputError);
  std::filesystem::remove_all(dir);
}

// A module's own limits met with the task's: an overlap is each joint's range, none is
// refused at robot.joint_limits, naming the module.
TEST(TaskReader, AHalfspaceIsAPointAndAUnitNormal) {
  const TaskSpec t = readTaskText(
      "format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0, 1]\n"
      "obstacles:\n  - {type: halfspace, point: [0, 0, 2], normal: [0, 0, -3]}\n",
      "ceiling.yaml");
  ASSERT_EQ(t.obstacles.size(), 1u);
  EXPECT_EQ(t.obstacles[0].type, ObstacleType::Halfspace);
  EXPECT_EQ(t.obstacles[0].normal, Eigen::Vector3d(0, 0, -1));
  EXPECT_DOUBLE_EQ(planeOffset(t.obstacles[0]), -2.0);  // solid where -z < -2: above z = 2
}

TEST(TaskReader, JointLimitsMustLeaveEveryModuleARange) {
  const auto dir = std::filesystem::temp_directory_path() / "modsynth_limits_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "kit.yaml") << "format: 1\nname: kit\nmodules:\n"
                                     "  - {name: m, type: dh-module, offset: 0.1, twist: {min: 0, max: 1},\n"
                                     "     position_limits: {min: -1, max: 2}}\n";
  std::ofstream(dir / "task.yaml") << "format: 1\ncatalog: kit.yaml\n"
                                      "robot: {modules: [m, m], joint_limits: {min: 0.5, max: 3}}\n"
                                      "targets:\n  - position: [0, 0, 1]\n";
  const TaskSpec t = readTaskFile((dir / "task.yaml").string());
  model::ChainOptions options;
  options.joint_limits = t.robot.joint_limits;
  const model::Chain chain = model::buildChain(t.catalog, t.robot.modules, options);
  EXPECT_EQ(chain.joints[1].lower, 0.5);
  EXPECT_EQ(chain.joints[1].upper, 2.0);
  std::ofstream(dir / "task.yaml") << "format: 1\ncatalog: kit.yaml\n"
                                      "robot: {modules: [m, m], joint_limits: {min: 2.5, max: 3}}\n"
                                      "targets:\n  - position: [0, 0, 1]\n";
  try {
    readTaskFile((dir / "task.yaml").string());
    ADD_FAILURE() << "limits without overlap accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task.yaml:3:40: robot.joint_limits: leaves no range for 'm', whose position "
                                         "limits are [-1, 2]"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace modsynth::task
