#pragma once
#include <string>

#include "modsynth/task/task_spec.hpp"

namespace modsynth::task {

/// Reads and validates a task file. Throws InputError with one line naming the file,
/// line, column and key; nothing is read past the first error.
TaskSpec readTaskFile(const std::string& path);

/// The same from text (`file` is used in messages and to resolve relative paths).
TaskSpec readTaskText(const std::string& yaml_text, const std::string& file);

}  // namespace modsynth::task
