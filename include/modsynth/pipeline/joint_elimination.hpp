#pragma once
// Whitman & Choset's joint elimination (Sec. V) and re-design from an earlier result,
// on top of the task solver's searches:
//   eliminate:  from a solved arm, each pair of neighbouring joints is merged
//               (synth/joint_merge.hpp) and the merged arm's seeding stage run from the
//               arm's own values (the inner optimization of Algorithm 1, by least
//               squares as Sec. VI suggests); the pairs are re-solved in full (targets,
//               obstacles, torques, trajectory), lowest residual first, each seeded
//               from its relaxed arm and checked from its URDF, until one holds;
//               repeated while one does.
//   warm start: the earlier result's design 1 and its joint angles seed a search of
//               that arm alone; when it does not solve, the task is searched as usual.
#include <optional>
#include <string>
#include <vector>

#include "modsynth/pipeline/task_solver.hpp"
#include "modsynth/results/result_file.hpp"
#include "modsynth/synth/candidate_search.hpp"

namespace modsynth::pipeline {

/// `task` with the robot fixed to `arm`'s modules and base placement (a grid's chosen
/// hole; a free base region stays free).
task::TaskSpec fixedArmTask(const task::TaskSpec& task, const synth::Candidate& arm);

struct EliminationOptions {
  int min_dof = 1;
  /// > 0: a quick look for a smaller arm (after a warm start): each merged arm gets its
  /// seed, and the first merge of each module sequence this many rounds of starts too
  /// (those a search without the seed makes first), instead of a full search.
  int quick_rounds = 0;
};

/// Eliminates joints from `start` (a solved run); every stage tried is appended to
/// `stages`. Returns the run with the fewest joints that was verified.
AssignedRun eliminateJoints(TaskSolver& solver, AssignedRun start, const EliminationOptions& options,
                            std::vector<results::EliminationStage>& stages);

/// A warm start: `task` with the robot fixed to the earlier design's modules and base
/// placement, and the seed: the design vector from its parameters, each target's joint
/// angles from the earlier target whose tool position is nearest.
struct WarmStart {
  task::TaskSpec task;
  synth::SeedStart seed;
  std::string detail;  ///< which design it came from
};
/// Throws task::InputError when `folder` holds no usable result for `task`.
WarmStart warmStart(const task::TaskSpec& task, const std::string& folder);

}  // namespace modsynth::pipeline
