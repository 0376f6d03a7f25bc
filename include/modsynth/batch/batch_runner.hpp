#pragma once
// `modsynth batch`: many tasks through the same pipeline as `synth`, each into
// OUTROOT/<task name>/ and each in a child process of its own (a crash stays with its
// task, and a task's result equals a lone `synth` of it). A result folder appears only
// when complete (pipeline::run stages and swaps it); one line per finished task goes
// to OUTROOT/summary.jsonl. Shards take every N-th task; --resume skips tasks whose
// folder is complete (its result.json was not cut short by a signal).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::batch {

struct BatchOptions {
  std::string out_root;
  int shard = 0, shards = 1;  ///< this shard takes tasks i with i % shards == shard
  bool resume = false;
  int jobs = 1;               ///< tasks at once
  /// Applied to each task's options after optionsFromTask (the CLI's overrides).
  std::function<void(pipeline::Options&)> adjust;
  /// The time limit of a task, from its file (the CLI may override it).
  std::function<double(const task::TaskSpec&)> time_limit;
  /// How each task file is read (the catalog of its CoBRA tasks).
  task::ReadOptions read;
  bool IsValid(std::string* why) const;
};

/// Reads a task list: one task file per line, relative to the list's folder; blank
/// lines and lines starting with # are skipped. Throws task::InputError.
std::vector<std::string> readTaskList(const std::string& list_file);

struct TaskOutcome {
  std::string file;
  std::string name;    ///< empty when the file could not be read
  std::string folder;  ///< OUTROOT/<name>
  /// Ran (its result may say cancelled), Resumed (complete before this run), BadInput,
  /// Failed (crashed, or no process), NotRun (the batch was stopped first, or another
  /// live batch is running the task: `error` says so).
  enum class Kind { Ran, Resumed, BadInput, Failed, NotRun } kind = Kind::Ran;
  results::Result result;  ///< Ran, Resumed: its result.json
  std::string error;       ///< BadInput, Failed: what happened
  bool solved() const { return (kind == Kind::Ran || kind == Kind::Resumed) && result.status == results::Status::Solved; }
};

struct BatchProgress {
  int done = 0, total = 0, not_solved = 0, bad = 0;
  double elapsed = 0.0, eta = 0.0;  ///< s; eta from the mean time per task so far
};

/// Runs this shard's share of `task_files`. `stop` (a signal's flag) stops launching
/// tasks and asks the running ones to stop (each then writes its best result, marked
/// cancelled, so --resume runs it again).
std::vector<TaskOutcome> runBatch(const std::vector<std::string>& task_files, const BatchOptions& options,
                                  const std::atomic<bool>& stop,
                                  const std::function<void(const BatchProgress&)>& progress);

/// Why a task's name cannot be its folder inside OUTROOT (one plain name: not empty, no
/// '/', not '.' or '..', no leading '.', no control character, at most 200 bytes); empty
/// when it can.
std::string folderNameError(const std::string& name);

/// The shard of this process: `--shard I/N` if given, else SLURM_ARRAY_TASK_ID and
/// SLURM_ARRAY_TASK_COUNT (minus SLURM_ARRAY_TASK_MIN), else 0/1. Throws task::InputError.
std::pair<int, int> shardOf(const std::string& shard_option);

}  // namespace modsynth::batch
