// The pipeline without the CLI: a run writes a folder that verifies from its own files,
// replaces an old folder whole, refuses a folder of someone else's files before any
// work, and a cancel or a time limit that falls inside planning still writes the best
// result, saying what stopped it.
#include "modsynth/pipeline/pipeline.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "modsynth/kinematics/chain_dynamics.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/task/text_file.hpp"

namespace modsynth::pipeline {
namespace {
namespace fs = std::filesystem;

// Three points of a 2-DoF dh arm; a sphere beside the arm so clearance is checked.
const char* kTask = R"(format: 1
name: three-points
catalog: dh
robot: {dof: {min: 2, max: 3}}
targets:
  - position: [-0.08585, 0.022156, 0.180378]
  - position: [-0.156318, 0.080359, -0.078618]
  - position: [-0.324453, 0.331469, 0.390659]
obstacles:
  - {type: sphere, center: [0.5, -0.5, 0.5], radius: 0.1}
solver: {seeds: 4, rng_seed: 5, threads: 1}
)";

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("modsynth_pipeline_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

Options optionsFor(const task::TaskSpec& task, const fs::path& out) {
  Options o = optionsFromTask(task);
  o.out_dir = out.string();
  return o;
}

results::Result readBack(const fs::path& out) {
  const std::string file = (out / results::kResultJson).string();
  return results::parseResultJson(task::readTextFile(file, "result", task::FileLimits::result), file);
}

TEST(Pipeline, ARunWritesAFolderThatVerifiesFromItsOwnFiles) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  const Report report = run(task, optionsFor(task, tmp.path / "out"), {}, run::Termination(60.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  EXPECT_FALSE(report.result.time_limited);
  EXPECT_FALSE(report.result.cancelled);
  for (const char* f : {"result.json", "design_1.urdf", "design_1_trajectory.csv", "design_1.svg"})
    EXPECT_TRUE(fs::is_regular_file(tmp.path / "out" / f)) << f;
  // The file says what the report says, and an independent check of the folder agrees.
  const results::Result back = readBack(tmp.path / "out");
  EXPECT_EQ(results::resultJson(back), results::resultJson(report.result));
  const scene::Scene scene(task);
  const FolderVerdict verdict = checkFolder(task, scene, (tmp.path / "out").string(), back);
  EXPECT_TRUE(verdict.allOk());
  EXPECT_EQ(verdict.reachedCount(), 3);
  // Nothing is left beside the folder.
  for (const auto& e : fs::directory_iterator(tmp.path)) EXPECT_EQ(e.path().filename(), "out");
}

// A one-joint dh arm reaches radius link_length.max = 0.3 at the offset's height, so the
// first target lies 2 cm beyond it, along a polytope face's normal (-x). The solver
// keeps 0.9 of the stated tolerance: the ball of 0.9 tol, not only the polytope inside
// it (0.726 tol along an axis, which needed tol 0.0276 here).
std::string edgeTask(double tolerance) {
  return fmt::format(R"(format: 1
name: edge
catalog: dh
robot: {{dof: {{min: 1, max: 1}}}}
link_length: {{min: 0.1, max: 0.3}}
targets:
  - {{position: [0.32, 0.0, 0.055], tolerance: {{position: {0}}}}}
  - {{position: [0.0, 0.3, 0.055], tolerance: {{position: {0}}}}}
solver: {{rng_seed: 1, threads: 1}}
)", tolerance);
}

TEST(Pipeline, ATargetJustOutOfReachIsReachedWithinNineTenthsOfItsTolerance) {
  TempDir tmp;
  // 0.02 / 0.9 = 0.0222: just above, the first target is reached and verified.
  const auto task = task::readTaskText(edgeTask(0.0225), "edge.yaml");
  const Report report = run(task, optionsFor(task, tmp.path / "in"), {}, run::Termination(60.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  const results::Result back = readBack(tmp.path / "in");
  const scene::Scene scene(task);
  const FolderVerdict verdict = checkFolder(task, scene, (tmp.path / "in").string(), back);
  EXPECT_TRUE(verdict.allOk());
  EXPECT_EQ(verdict.reachedCount(), 2);
  ASSERT_EQ(back.designs.size(), 1u);
  // At least the 2 cm the arm falls short by, at most the ball's radius (give or take
  // Ipopt's row tolerance and the URDF's six digits).
  EXPECT_GE(back.designs[0].targets[0].position_error, 0.02 - 1e-9);
  EXPECT_LE(back.designs[0].targets[0].position_error, 0.9 * 0.0225 + 1e-6);
  // Just below, it is left out, though the stated tolerance (0.0215) would allow 2 cm.
  const auto tight = task::readTaskText(edgeTask(0.0215), "edge.yaml");
  const Report partial = run(tight, optionsFor(tight, tmp.path / "out"), {}, run::Termination(60.0));
  EXPECT_EQ(partial.result.status, results::Status::Partial);
  EXPECT_EQ(partial.result.unreached_targets, std::vector<int>{0});
}

// The design vector result.json's parameters give the chain.
Eigen::VectorXd designVector(const model::Chain& chain, const results::DesignResult& design) {
  Eigen::VectorXd d(chain.numDesign());
  for (int i = 0; i < chain.numDesign(); ++i)
    for (const auto& [name, value] : design.parameters)
      if (name == chain.design[i].name) d[i] = value;
  return d;
}

// The effort in result.json (the check's, inverse dynamics on the URDF's links) against
// the chain's own (kinematics::motionEffort, which ranks designs by effort: its links'
// inertials from the chain and its own kinematics) over the motion file's rows, on the
// shipped wearable arm.
TEST(Pipeline, TheMotionsEffortAgreesWithTheChainsDynamics) {
  TempDir tmp;
  const auto task = task::readTaskFile(std::string(MODSYNTH_SOURCE_DIR) + "/data/tasks/hebi-wearable.yaml");
  const Report report = run(task, optionsFor(task, tmp.path / "out"), {}, run::Termination(600.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  const results::DesignResult& design = report.result.designs.at(0);
  const model::Chain chain = model::buildChain(task.catalog, design.modules, synth::chainOptions(task));
  const Eigen::VectorXd d = designVector(chain, design);
  const std::string file = (tmp.path / "out" / design.motion.file).string();
  const auto rows = results::parseTrajectoryCsv(task::readTextFile(file, "motion", task::FileLimits::motion), file, chain.numJoints(), true);
  ASSERT_GT(rows.q.size(), 10u);
  const double effort =
      kinematics::motionEffort(kinematics::ChainDynamics(chain, d, task.gravity), rows.t, rows.q, rows.qd, rows.qdd);
  EXPECT_GT(effort, 0.0);
  // The URDF rounds lengths and masses to 6 digits.
  EXPECT_NEAR(design.motion.effort, effort, 1e-4 * effort);
}

// The loads in result.json (the check's, from the URDF's masses between joints and the
// catalog's) against the chain's own (model::carriedMass over its bodies), on the
// shipped load-limit task; a task whose limit is a gram lower refuses the same folder.
TEST(Pipeline, TheLoadsAgreeWithTheChainAndALowerLimitRefusesTheDesign) {
  TempDir tmp;
  const auto task = task::readTaskFile(std::string(MODSYNTH_SOURCE_DIR) + "/data/tasks/hebi-load-limits.yaml");
  const Report report = run(task, optionsFor(task, tmp.path / "out"), {}, run::Termination(600.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  EXPECT_EQ(results::resultJson(readBack(tmp.path / "out")), results::resultJson(report.result));
  const results::DesignResult& design = report.result.designs.at(0);
  const model::Chain chain = model::buildChain(task.catalog, design.modules, synth::chainOptions(task));
  const Eigen::VectorXd d = designVector(chain, design);
  ASSERT_EQ(design.loads.size(), chain.carried_limits.size());
  ASSERT_FALSE(design.loads.empty());
  for (std::size_t k = 0; k < design.loads.size(); ++k) {
    const auto& l = design.loads[k];
    EXPECT_EQ(l.module, chain.carried_limits[k].module + 1);
    EXPECT_EQ(l.max_kg, 0.32);
    EXPECT_LE(l.carried_kg, l.max_kg);
    // The URDF rounds lengths and masses to 6 digits.
    EXPECT_NEAR(l.carried_kg, model::carriedMass(chain, l.module - 1, d), 1e-5) << l.name;
  }
  task::TaskSpec lower = task;
  lower.robot.max_carried_mass["X5-4"] = design.loads[0].carried_kg - 1e-3;
  const scene::Scene scene(lower);
  const FolderVerdict verdict = checkFolder(lower, scene, (tmp.path / "out").string(), readBack(tmp.path / "out"));
  ASSERT_EQ(verdict.designs.size(), 1u);
  EXPECT_FALSE(verdict.designs[0].loads.at(0).ok());
  EXPECT_EQ(verdict.reachedCount(), 0);
  EXPECT_FALSE(verdict.allOk());
}

// Two targets either side of a plate that the straight joint motion between them
// crosses. With one NLP iteration no path through the waypoints holds, but both targets
// do: the design is taken and the planner goes around the plate (or the other way
// round a joint). Before, such a design was dropped and the search ran on.
TEST(Pipeline, ADesignWhoseWaypointsCrossAPlateIsPlannedBetweenItsTargets) {
  TempDir tmp;
  const auto task = task::readTaskText(R"(format: 1
name: plate
catalog: dh
robot: {modules: [dh-module, dh-module, dh-module]}
link_length: {min: 0.0, max: 0.5}
targets:
  - position: [0.45, -0.25, 0.1]
  - position: [0.45, 0.25, 0.1]
obstacles:
  - {type: box, center: [0.45, 0, 0.1], size: [0.3, 0.02, 0.3]}
solver: {seeds: 4, rng_seed: 2, threads: 1}
)",
                                         "plate.yaml");
  Options o = optionsFor(task, tmp.path / "out");
  o.synth.nlp.max_iterations = 1;
  const Report report = run(task, o, {}, run::Termination(120.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  ASSERT_EQ(report.result.designs.size(), 1u);
  const auto& d = report.result.designs[0];
  EXPECT_FALSE(d.nlp.path_holds);
  ASSERT_EQ(d.segments.size(), 1u);
  EXPECT_TRUE(d.segments[0].status == "planned" || d.segments[0].status == "direct") << d.segments[0].status;
  EXPECT_TRUE(d.trajectory_ok);
  const scene::Scene scene(task);
  const results::Result back = readBack(tmp.path / "out");
  EXPECT_FALSE(back.designs[0].nlp.path_holds);
  EXPECT_TRUE(checkFolder(task, scene, (tmp.path / "out").string(), back).allOk());
}

TEST(Pipeline, ARerunReplacesTheWholeFolder) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  {  // an earlier run that wrote a second design
    results::OutputFolder earlier((tmp.path / "out").string());
    earlier.write("design_2.urdf", "an old run's second design");
    earlier.commit();
  }
  run(task, optionsFor(task, tmp.path / "out"), {}, run::Termination(60.0));
  EXPECT_FALSE(fs::exists(tmp.path / "out" / "design_2.urdf"));
  EXPECT_TRUE(fs::exists(tmp.path / "out" / "design_1.urdf"));
}

TEST(Pipeline, AFolderOfOtherFilesIsRefusedBeforeAnyWork) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  fs::create_directories(tmp.path / "out");
  std::ofstream(tmp.path / "out" / "notes.txt") << "mine";
  int progress_calls = 0;
  EXPECT_THROW(run(task, optionsFor(task, tmp.path / "out"), [&](const run::Progress&) { ++progress_calls; },
                   run::Termination(60.0)),
               task::InputError);
  EXPECT_EQ(progress_calls, 0);
  EXPECT_TRUE(fs::exists(tmp.path / "out" / "notes.txt"));
  EXPECT_FALSE(fs::exists(tmp.path / "out" / "result.json"));
}

TEST(Pipeline, ACancelDuringPlanningStillWritesTheBestDesign) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  std::atomic<bool> cancel{false};
  bool planning_seen = false;
  const Report report = run(
      task, optionsFor(task, tmp.path / "out"),
      [&](const run::Progress& p) {
        if (p.stage == "planning") planning_seen = true, cancel = true;
      },
      run::Termination(60.0, &cancel));
  ASSERT_TRUE(planning_seen);
  const results::Result back = readBack(tmp.path / "out");
  EXPECT_TRUE(back.cancelled);
  EXPECT_FALSE(back.time_limited);
  // Every target was reached, the trajectory was not planned: partial, not solved.
  EXPECT_EQ(back.status, results::Status::Partial);
  ASSERT_EQ(back.designs.size(), 1u);
  EXPECT_EQ(back.designs[0].targets.size(), 3u);
  EXPECT_FALSE(back.designs[0].trajectory_ok);
}

TEST(Pipeline, ATimeLimitInsidePlanningIsReportedAsSuch) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  const run::Termination limit(3.0);
  const Report report = run(
      task, optionsFor(task, tmp.path / "out"),
      [&](const run::Progress& p) {
        // Synthesis is done; let the deadline pass before planning starts.
        if (p.stage == "planning")
          std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, limit.remaining()) + 0.01));
      },
      limit);
  const results::Result back = readBack(tmp.path / "out");
  EXPECT_TRUE(back.time_limited);
  EXPECT_FALSE(back.cancelled);
  EXPECT_EQ(back.status, results::Status::Partial);
  EXPECT_FALSE(back.designs.at(0).trajectory_ok);
}

TEST(Pipeline, ASearchStoppedBeforeAnyDesignIsATimeout) {
  TempDir tmp;
  const auto task = task::readTaskText(kTask, "t.yaml");
  std::atomic<bool> cancel{true};
  const Report report = run(task, optionsFor(task, tmp.path / "out"), {}, run::Termination(60.0, &cancel));
  EXPECT_EQ(report.result.status, results::Status::Timeout);
  EXPECT_TRUE(report.result.designs.empty());
  EXPECT_EQ(report.result.unreached_targets, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(fs::exists(tmp.path / "out" / "result.json"));
}

}  // namespace
}  // namespace modsynth::pipeline
