#pragma once
#include <optional>
#include <string>

#include "modsynth/synth/task_generator.hpp"

namespace modsynth::cli {

struct SynthArgs {
  std::string task_file;
  std::string out_dir;
  std::optional<int> seeds, threads;
  std::optional<double> time_limit;
  std::optional<long long> rng_seed;
  std::optional<std::string> planner;
  std::optional<double> plan_time;
  std::string method = "nlp";
  bool quiet = false;
};

/// `modsynth synth`: returns the exit status (0 solved, 3 not fully solved).
int runSynth(const SynthArgs& args);

/// `modsynth verify TASK OUTDIR`: 0 when every target is reached by a design, else 3.
int runVerify(const std::string& task_file, const std::string& out_dir);

/// `modsynth gen-tasks`: writes `count` generated tasks into `dir`; returns 0.
int runGenTasks(synth::GeneratorOptions options, int count, const std::string& dir);

}  // namespace modsynth::cli
