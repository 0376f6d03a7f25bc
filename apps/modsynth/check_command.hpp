#pragma once
#include <string>

#include "modsynth/task/task_spec.hpp"

namespace modsynth::cli {

/// The one-screen summary `modsynth check` prints for a valid task.
std::string taskSummary(const task::TaskSpec& task);

}  // namespace modsynth::cli
