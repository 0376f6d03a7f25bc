#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "modsynth/batch/batch_runner.hpp"
#include "modsynth/task/input_error.hpp"
#include "signals.hpp"

namespace modsynth::cli {
namespace {

std::string kindOf(const batch::TaskOutcome& t) {
  using K = batch::TaskOutcome::Kind;
  switch (t.kind) {
    case K::BadInput: return "bad input";
    case K::Failed: return "failed";
    case K::NotRun: return "not run";
    case K::Resumed:
    case K::Ran: return t.result.cancelled ? std::string("cancelled") : results::to_string(t.result.status);
  }
  return "?";
}

}  // namespace

int runBatch(const BatchArgs& args) {
  std::vector<std::string> files = args.task_files;
  if (!args.list.empty()) {
    const auto listed = batch::readTaskList(args.list);
    files.insert(files.end(), listed.begin(), listed.end());
  }
  if (files.empty()) throw task::InputError("modsynth batch: no tasks (give task files or --list FILE)");
  batch::BatchOptions o;
  o.out_root = args.out_root;
  std::tie(o.shard, o.shards) = batch::shardOf(args.shard);
  o.resume = args.resume;
  o.jobs = args.jobs;
  o.read.catalog = args.catalog;
  o.read.catalog_for_cobra_only = true;
  // With several tasks at once each gets its share of the cores, unless told otherwise.
  const int threads = args.threads ? *args.threads : args.jobs > 1 ? 1 : 0;
  const pipeline::ExtraFiles extras = *pipeline::extraFilesFromString(args.files);  // checked by the flag's validator
  o.adjust = [&args, threads, extras](pipeline::Options& p) {
    p.extras = extras;
    if (args.seeds) p.synth.seeds = *args.seeds;
    if (args.rng_seed) p.synth.rng_seed = *args.rng_seed;
    if (args.threads || args.jobs > 1) p.synth.threads = threads;
  };
  o.time_limit = [&args](const task::TaskSpec& t) { return args.time_limit.value_or(t.solver.time_limit); };
  std::string why;
  if (!o.IsValid(&why)) throw task::InputError("modsynth batch: " + why);

  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto outcomes = batch::runBatch(files, o, installStopHandlers(), [&](const batch::BatchProgress& p) {
    if (args.quiet) return;
    const std::string line = fmt::format("batch: {}/{} done, {} not solved, {} bad input | {:.1f} s | ETA {:.0f} s",
                                         p.done, p.total, p.not_solved, p.bad, p.elapsed, p.eta);
    if (tty) fmt::print(stderr, "\r\033[K{}{}", line, p.done == p.total ? "\n" : "");
    else fmt::print(stderr, "{}\n", line);
  });

  int solved = 0, bad = 0;
  fmt::print("{:<36} {:<12} {:>8} {:>9}  {}\n", "task", "status", "joints", "time (s)", "folder");
  for (const auto& t : outcomes) {
    std::vector<int> joints;
    for (const auto& d : t.result.designs) joints.push_back(d.dof);
    fmt::print("{:<36} {:<12} {:>8} {:>9.2f}  {}\n", t.name.empty() ? t.file : t.name, kindOf(t),
               joints.empty() ? "-" : fmt::format("{}", fmt::join(joints, "+")), t.result.time_s,
               t.kind == batch::TaskOutcome::Kind::BadInput ? t.error : t.folder);
    solved += t.solved();
    bad += t.kind == batch::TaskOutcome::Kind::BadInput;
  }
  fmt::print("{} of {} tasks solved{}; summary: {}/summary.jsonl\n", solved, outcomes.size(),
             bad ? fmt::format(", {} with bad input", bad) : "", args.out_root);
  if (bad > 0) return 1;
  return solved == static_cast<int>(outcomes.size()) ? 0 : 3;
}

}  // namespace modsynth::cli
