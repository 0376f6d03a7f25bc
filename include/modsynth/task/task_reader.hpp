#pragma once
#include <string>

#include "modsynth/task/task_spec.hpp"

namespace modsynth::task {

struct ReadOptions {
  /// The catalog of a CoBRA task (docs/COBRA.md), which names none: a built-in catalog's
  /// name or a catalog file's path; empty: hebi-x. A modsynth task names its own
  /// (`catalog:`), and one given here for it is bad input.
  std::string catalog;
  /// `catalog` is for the CoBRA tasks among many (batch): a modsynth task keeps its own.
  bool catalog_for_cobra_only = false;
};

/// Reads and validates a task file: a modsynth task (docs/TASK_FORMAT.md) or a CoBRA
/// task (docs/COBRA.md). Throws InputError with one line naming the file,
/// line, column and key; nothing is read past the first error.
TaskSpec readTaskFile(const std::string& path, const ReadOptions& options = {});

/// The same from text (`file` is used in messages and to resolve relative paths).
TaskSpec readTaskText(const std::string& yaml_text, const std::string& file, const ReadOptions& options = {});

}  // namespace modsynth::task
