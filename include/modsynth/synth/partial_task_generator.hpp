#pragma once
// Partially infeasible dh tasks with known truth (for max-subtask and multi-design):
//   - a feasible task of a random arm (generateDhTask) plus `infeasible` targets, each
//     moved into a new obstacle, beyond every arm's reach, or behind a wall that spans
//     more than any arm can reach around, at random places in the target list;
//   - or a two-region task: a wall through x = 0, a base grid with one hole on each side,
//     and targets of a random arm on each side, so no single arm reaches both.
// The truth file says which targets are feasible and why the others are not.
#include <cstdint>
#include <string>

#include "modsynth/synth/task_generator.hpp"

namespace modsynth::synth {

struct PartialTaskOptions {
  GeneratorOptions feasible;  ///< the feasible part
  int infeasible = 1;         ///< targets no design can reach
  bool two_region = false;    ///< instead: targets on both sides of a wall
  double wall_offset = 0.5;   ///< two-region: the base holes at x = -offset and +offset
};

struct PartialTask {
  std::string yaml;   ///< the task file
  std::string truth;  ///< JSON: {"feasible": [...], "infeasible": [{"target": i, "why": ...}], ...}
};

/// Throws std::runtime_error if no valid task is found in a bounded number of draws.
PartialTask generatePartialTask(const PartialTaskOptions& options, const std::string& name);

}  // namespace modsynth::synth
