// Joint elimination and warm starts through the pipeline: from the most joints a dh
// task allows down to the fewest that solve it, each stage verified and recorded, the
// written design checked from its files; a warm start from that folder solves a task
// with a moved target from the seed, and a folder with no result is bad input.
#include "modsynth/pipeline/joint_elimination.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::pipeline {
namespace {
namespace fs = std::filesystem;

// Three points of a 2-DoF dh arm (the campos-dh-3pt example).
std::string taskText(double first_x) {
  return "format: 1\nname: three-points\ncatalog: dh\nrobot: {dof: {min: 2, max: 4}, eliminate: true}\n"
         "targets:\n  - position: [" + std::to_string(first_x) + ", 0.022156, 0.180378]\n"
         "  - position: [-0.156318, 0.080359, -0.078618]\n  - position: [-0.324453, 0.331469, 0.390659]\n"
         "solver: {seeds: 8, rng_seed: 1, threads: 1}\n";
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("modsynth_elimination_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(JointElimination, FromFourJointsDownToTwoEachStageVerified) {
  TempDir tmp;
  const auto task = task::readTaskText(taskText(-0.08585), "t.yaml");
  ASSERT_TRUE(task.robot.eliminate);
  Options o = optionsFromTask(task);
  o.out_dir = (tmp.path / "out").string();
  const Report report = run(task, o, {}, run::Termination(120.0));
  ASSERT_EQ(report.result.status, results::Status::Solved);
  const auto& stages = report.result.elimination;
  ASSERT_EQ(stages.size(), 2u);  // 4 -> 3 -> 2; dof.min is 2, so no stage tries 1
  EXPECT_EQ(stages[0].joints_before, 4);
  EXPECT_EQ(stages[1].joints_after, 2);
  for (const auto& s : stages) {
    EXPECT_TRUE(s.verified);
    EXPECT_EQ(s.merged.size(), 2u);
    EXPECT_EQ(s.merged[1], s.merged[0] + 1);
    EXPECT_LE(s.residual_after_elimination, s.residual_at_merge);
    EXPECT_EQ(static_cast<int>(s.modules_after.size()), s.joints_after);
  }
  ASSERT_EQ(report.result.designs.size(), 1u);
  EXPECT_EQ(report.result.designs[0].dof, 2);
  const scene::Scene scene(task);
  EXPECT_TRUE(checkFolder(task, scene, o.out_dir, report.result).allOk());

  // A target moved by 5 mm, started from that folder: solved from the seed, 2 joints.
  const auto moved = task::readTaskText(taskText(-0.08085), "moved.yaml");
  Options w = optionsFromTask(moved);
  w.eliminate = false;
  w.warm_start = o.out_dir;
  w.out_dir = (tmp.path / "warm").string();
  const Report warm = run(moved, w, {}, run::Termination(120.0));
  ASSERT_TRUE(warm.result.warm_start.has_value());
  EXPECT_TRUE(warm.result.warm_start->used) << warm.result.warm_start->detail;
  ASSERT_EQ(warm.result.status, results::Status::Solved);
  EXPECT_EQ(warm.result.designs[0].dof, 2);
  const scene::Scene moved_scene(moved);
  EXPECT_TRUE(checkFolder(moved, moved_scene, w.out_dir, warm.result).allOk());

  // A folder without a result is bad input, named.
  w.warm_start = (tmp.path / "nothing").string();
  w.out_dir = (tmp.path / "never").string();
  try {
    run(moved, w, {}, run::Termination(60.0));
    FAIL() << "accepted a warm start from a folder with no result";
  } catch (const task::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing/result.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp.path / "never" / "result.json"));
}

}  // namespace
}  // namespace modsynth::pipeline
