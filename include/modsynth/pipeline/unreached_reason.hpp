#pragma once
// Why a target is not reached: proved by a check (it is out of every candidate's reach,
// or too close to an obstacle for the tool), or what the search found (reached alone but
// not with its orientation, its obstacles, its torque limits, or the other targets), or
// nothing found within the budget. The codes are result.json's (docs/RESULT_FORMAT.md).
#include <string>
#include <vector>

#include "modsynth/results/result_file.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::pipeline {

using UnreachedReason = results::UnreachedResult;

/// The targets no design of `task` can reach, each with its proof.
std::vector<UnreachedReason> provedUnreachable(const task::TaskSpec& task, const scene::Scene& scene);

/// `task` with only the targets `targets` (indices, in order).
task::TaskSpec subtask(const task::TaskSpec& task, const std::vector<int>& targets);

}  // namespace modsynth::pipeline
