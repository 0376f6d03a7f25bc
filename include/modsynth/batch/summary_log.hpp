#pragma once
// OUTROOT/summary.jsonl: one JSON line per finished task, appended under an exclusive
// flock and written with one write() call, so shards that append at the same time never
// interleave or lose a line.
#include <set>
#include <string>

#include "modsynth/results/result_file.hpp"

namespace modsynth::batch {

/// The line of a finished task: its name, file, status, joints per design, time and folder.
std::string summaryLine(const std::string& task_file, const std::string& folder, const results::Result& result);

/// Appends `line` (one JSON object, no newline) to `path`. Throws std::runtime_error.
void appendSummaryLine(const std::string& path, const std::string& line);

/// The task names that have a line in `path` (none if it does not exist).
std::set<std::string> summarizedTasks(const std::string& path);

}  // namespace modsynth::batch
