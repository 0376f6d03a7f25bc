#pragma once
// The subcommands of the CLI. Each returns the exit status (docs/RESULT_FORMAT.md):
// 0 done, 3 ran but not fully solved; bad input throws task::InputError (exit 1).
#include <optional>
#include <string>
#include <vector>

#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/synth/task_generator.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::cli {

/// `modsynth check TASK`: prints the task's summary; 0.
int runCheck(const std::string& task_file, const task::ReadOptions& read);
/// The one-screen summary `check` prints.
std::string taskSummary(const task::TaskSpec& task);

struct SynthArgs {
  std::string task_file;
  std::string out_dir;
  std::optional<int> seeds, threads;
  std::optional<double> time_limit;
  std::optional<std::uint64_t> rng_seed;
  std::optional<std::string> planner;
  std::optional<double> plan_time;
  std::optional<int> plan_iterations;
  std::string method = "nlp";
  bool eliminate = false;
  std::string warm_start;  ///< an earlier OUTDIR
  std::string files = "all";  ///< --files: which extra files to write
  bool quiet = false;
  std::string shard;  ///< --shard I/N: one shard of the search into OUTDIR (a part to merge)
  task::ReadOptions read;  ///< --catalog
};

/// `modsynth synth`: 0 solved (every target and the trajectory verified), else 3. With
/// --shard: 0 when the shard's part was written whole, 3 when it was stopped.
int runSynth(const SynthArgs& args);
/// What `synth` runs with: the task's settings and the flags.
pipeline::Options synthOptions(const SynthArgs& args, const task::TaskSpec& task);
/// `synth`'s run of the pipeline and its summary on stdout.
int synthesize(const SynthArgs& args, const task::TaskSpec& task, const pipeline::Options& options);
/// `synth --shard I/N -o PART`: PART/shard.json and PART/rounds.bin (`task_text`: the
/// task file's bytes, hashed into shard.json).
int runShardPart(const SynthArgs& args, const task::TaskSpec& task, const std::string& task_text,
                 pipeline::Options options);

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out_dir;
  std::optional<int> threads;
  bool quiet = false;
};

/// `modsynth merge PART... -o OUTDIR`: the whole search's result from its shards' parts,
/// as `synth` would have written it; the exit status is synth's.
int runMerge(const MergeArgs& args);

struct BatchArgs {
  std::vector<std::string> task_files;
  std::string list;      ///< --list FILE
  std::string out_root;  ///< -o OUTROOT
  std::string shard;     ///< --shard I/N (empty: from Slurm's environment, or 0/1)
  bool resume = false;
  int jobs = 1;
  std::optional<int> seeds, threads;
  std::optional<double> time_limit;
  std::optional<std::uint64_t> rng_seed;
  std::string files = "all";  ///< --files: which extra files to write per task
  std::string catalog;        ///< --catalog: of its CoBRA tasks
  bool quiet = false;
};

/// `modsynth batch`: 0 every task solved, 3 some not, 1 some bad input (the rest ran).
int runBatch(const BatchArgs& args);

/// `modsynth verify TASK OUTDIR`: 0 when every target and trajectory verifies, else 3.
int runVerify(const std::string& task_file, const std::string& out_dir, const task::ReadOptions& read);

/// `modsynth gen-tasks`: writes `count` generated tasks into `dir` (with truth files
/// when some targets are infeasible by construction, or for two-region tasks); 0.
int runGenTasks(synth::GeneratorOptions options, int count, const std::string& dir, int infeasible, bool two_region,
                bool hebi);

}  // namespace modsynth::cli
