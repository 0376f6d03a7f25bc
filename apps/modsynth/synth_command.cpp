#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/task/text_file.hpp"
#include "signals.hpp"

namespace modsynth::cli {

pipeline::Options synthOptions(const SynthArgs& args, const task::TaskSpec& task) {
  pipeline::Options options = pipeline::optionsFromTask(task);
  options.out_dir = args.out_dir;
  options.extras = *pipeline::extraFilesFromString(args.files);  // checked by the flag's validator
  if (args.seeds) options.synth.seeds = *args.seeds;
  if (args.threads) options.synth.threads = *args.threads;
  if (args.rng_seed) options.synth.rng_seed = *args.rng_seed;
  if (args.planner) {
    const auto kind = task::plannerKindFromString(*args.planner);
    if (!kind) throw task::InputError("modsynth synth: --planner: expected rrtconnect, rrtstar or none");
    options.refine.plan = *kind != task::PlannerKind::None;
    if (options.refine.plan) options.plan.planner = *kind;
  }
  if (args.plan_time) options.plan.time_per_segment = *args.plan_time;
  if (args.plan_iterations) options.plan.iterations_per_segment = *args.plan_iterations;
  options.method = args.method == "ga" ? pipeline::Method::Ga : pipeline::Method::Nlp;
  if (args.eliminate) options.eliminate = true;
  options.warm_start = args.warm_start;
  if (const char* level = std::getenv("MODSYNTH_IPOPT_PRINT")) options.synth.nlp.print_level = std::atoi(level);
  // Diagnostic: Ipopt's quasi-Newton Hessian instead of LagrangianHessian (side-by-side runs).
  if (const char* v = std::getenv("MODSYNTH_QUASI_NEWTON")) options.synth.nlp.newton = std::atoi(v) == 0;
  std::string why;
  if (!options.IsValid(&why)) throw task::InputError("modsynth synth: " + why);
  return options;
}

int runSynth(const SynthArgs& args) {
  const std::string text = task::readTextFile(args.task_file, "task file", task::FileLimits::task);
  const task::TaskSpec task = task::readTaskText(text, args.task_file, args.read);
  pipeline::Options options = synthOptions(args, task);
  if (!args.shard.empty()) {
    return runShardPart(args, task, text, options);
  }
  return synthesize(args, task, options);
}

int synthesize(const SynthArgs& args, const task::TaskSpec& task, const pipeline::Options& options) {
  const run::Termination termination(args.time_limit.value_or(task.solver.time_limit), &installStopHandlers());
  ProgressLine progress(args.quiet);
  const pipeline::Report report =
      pipeline::run(task, options, [&](const run::Progress& p) { progress(p); }, termination);
  progress.done();
  if (!args.quiet) fmt::print(stderr, "{}", skippedCandidates(report.result));
  if (!args.quiet)
    for (const auto& r : report.result.refinement)
      if (!r.added_via_points.empty())
        fmt::print(stderr, "round {}: {} segment(s) could not be connected; added {} via point(s), synthesizing again\n",
                   r.round, r.failed_segments, r.added_via_points.size());
  fmt::print("{}", resultSummary(report.result,
                                 (std::filesystem::path(args.out_dir) / results::kResultJson).string()));
  return report.solved() ? 0 : 3;
}

}  // namespace modsynth::cli
