// modsynth: the command line. Parses arguments, calls the library, maps statuses to
// exit codes (docs/RESULT_FORMAT.md): 0 done, 1 bad input or usage, 2 internal error,
// 3 ran but not fully solved.
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.hpp"
#include "modsynth/geometry/triangle_mesh.hpp"
#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/whole_number.hpp"

namespace {

constexpr int kExitInput = 1;

// Flag values are checked like task values: CLI11's number checks let NaN through, and
// an unsigned flag would take "-1" as 2^64 - 1.
std::optional<double> finiteNumber(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

const CLI::Validator kFinitePositive(
    [](std::string& text) -> std::string {
      const auto v = finiteNumber(text);
      return v && *v > 0.0 ? "" : "expected a finite number > 0, got '" + text + "'";
    },
    "NUMBER > 0");

CLI::Validator finiteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const auto v = finiteNumber(text);
        return v && *v >= lo && *v <= hi ? "" : fmt::format("expected a number from {} to {}, got '{}'", lo, hi, text);
      },
      fmt::format("NUMBER in [{} - {}]", lo, hi));
}

const CLI::Validator kUnsigned64(
    [](std::string& text) -> std::string {
      return modsynth::task::parseUnsigned64(text)
                 ? ""
                 : "expected a whole number from 0 to 18446744073709551615, got '" + text + "'";
    },
    "0 .. 2^64-1");
constexpr int kExitInternal = 2;
constexpr int kExitStopped = 130;  // 128 + SIGINT, as a shell reports a run stopped by Ctrl-C

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"modsynth: synthesizes task-specific modular robot arms from a task file.\n"
               "Task format: docs/TASK_FORMAT.md; results: docs/RESULT_FORMAT.md.",
               "modsynth"};
  app.set_version_flag("--version", "modsynth 0.1.0");
  app.require_subcommand(1);

  std::string task_file;
  modsynth::task::ReadOptions read;
  const char* catalog_help = "a CoBRA task's catalog: dh, hebi-x (default), a catalog file or a Timor module set";
  CLI::App* check = app.add_subcommand("check", "Validate a task file and print a one-screen summary (exit 0 or 1)");
  check->add_option("TASK", task_file, "task file (YAML, or a CoBRA task's JSON)")->required();
  check->add_option("--catalog", read.catalog, catalog_help);

  modsynth::cli::SynthArgs sargs;
  CLI::App* synth = app.add_subcommand("synth", "Synthesize a design and trajectory for a task; write OUTDIR "
                                                "(exit 0 solved, 3 not fully solved)");
  synth->add_option("TASK", sargs.task_file, "task file (YAML, or a CoBRA task's JSON)")->required();
  synth->add_option("--catalog", sargs.read.catalog, catalog_help);
  synth->add_option("-o,--out", sargs.out_dir, "output folder (created if missing; replaced whole when written)")
      ->required();
  synth->add_option("--seeds", sargs.seeds, "starts per round (overrides solver.seeds)")->check(CLI::Range(1, 100000));
  synth->add_option("--time-limit", sargs.time_limit, "wall seconds for the run (overrides solver.time_limit)")
      ->check(kFinitePositive);
  synth->add_option("--threads", sargs.threads, "threads, 0 = every core the process may use (overrides solver.threads)")
      ->check(CLI::Range(0, 256));
  synth->add_option("--rng-seed", sargs.rng_seed, "random seed, 0 .. 2^64-1 (overrides solver.rng_seed)")
      ->check(kUnsigned64);
  synth->add_option("--planner", sargs.planner, "rrtconnect, rrtstar or none (overrides planning.planner)")
      ->check(CLI::IsMember({"rrtconnect", "rrtstar", "none"}));
  synth->add_option("--plan-iterations", sargs.plan_iterations,
                    "planner iterations per segment (overrides planning.iterations_per_segment)")
      ->check(CLI::Range(1, 100000000));
  synth->add_option("--plan-time", sargs.plan_time,
                    "wall-clock cap per segment in s (overrides planning.time_per_segment)")
      ->check(kFinitePositive);
  synth->add_option("--method", sargs.method, "nlp (default) or ga: Campos et al.'s genetic baseline")
      ->check(CLI::IsMember({"nlp", "ga"}));
  synth->add_flag("--eliminate", sargs.eliminate,
                  "start from the most joints and merge joints while the arm still solves (sets robot.eliminate)");
  synth->add_option("--warm-start", sargs.warm_start,
                    "an earlier result folder of a similar task: its design seeds the search");
  const CLI::Validator files_check(
      [](std::string& text) -> std::string {
        return modsynth::pipeline::extraFilesFromString(text)
                   ? ""
                   : "expected all, checked, or a comma-separated list of svg, html, hrdf, parts; got '" + text + "'";
      },
      "FILES");
  const char* files_help =
      "extra files per design: all (default), checked (only result.json, the URDF and the CSVs verify reads), or a "
      "list such as svg,hrdf";
  synth->add_option("--files", sargs.files, files_help)->check(files_check);
  synth->add_flag("--quiet", sargs.quiet, "no progress on stderr");
  synth->add_option("--shard", sargs.shard,
                    "I/N: search only shard I (0 <= I < N) of every level's candidates and write OUTDIR as a part "
                    "for `modsynth merge`");

  modsynth::cli::MergeArgs margs;
  CLI::App* merge = app.add_subcommand(
      "merge", "Merge the parts of one search's shards (synth --shard) into the result synth writes (exit as synth)");
  merge->add_option("PART", margs.parts, "every shard's part (any order)")->required();
  merge->add_option("-o,--out", margs.out_dir, "output folder, as synth's")->required();
  merge->add_option("--threads", margs.threads, "threads, 0 = every core the process may use")->check(CLI::Range(0, 256));
  merge->add_flag("--quiet", margs.quiet, "no progress on stderr");

  modsynth::cli::BatchArgs bargs;
  CLI::App* batch = app.add_subcommand(
      "batch", "Run many tasks, each into OUTROOT/<task name>/, one line each in OUTROOT/summary.jsonl "
               "(exit 0 all solved, 3 some not, 1 some bad input)");
  batch->add_option("TASK", bargs.task_files, "task files (YAML)");
  batch->add_option("--list", bargs.list, "a file of task files, one per line, relative to it");
  batch->add_option("-o,--out", bargs.out_root, "output root (created if missing)")->required();
  batch->add_option("--shard", bargs.shard,
                    "I/N: run tasks i with i % N == I (default: SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, or 0/1)");
  batch->add_flag("--resume", bargs.resume, "skip tasks whose result folder is complete");
  batch->add_option("--jobs", bargs.jobs, "tasks at once (each then 1 thread unless --threads)")
      ->check(CLI::Range(1, 256));
  batch->add_option("--seeds", bargs.seeds, "starts per round, every task")->check(CLI::Range(1, 100000));
  batch->add_option("--time-limit", bargs.time_limit, "wall seconds per task")->check(kFinitePositive);
  batch->add_option("--threads", bargs.threads, "threads per task, 0 = every core the process may use")->check(CLI::Range(0, 256));
  batch->add_option("--rng-seed", bargs.rng_seed, "random seed, every task")->check(kUnsigned64);
  batch->add_option("--files", bargs.files, files_help)->check(files_check);
  batch->add_option("--catalog", bargs.catalog, "the catalog of its CoBRA tasks (a modsynth task names its own)");
  batch->add_flag("--quiet", bargs.quiet, "no progress on stderr");

  std::string verify_dir;
  CLI::App* verify = app.add_subcommand("verify", "Re-check a result folder from its files alone (exit 0 or 3)");
  verify->add_option("TASK", task_file, "task file (YAML, or a CoBRA task's JSON)")->required();
  verify->add_option("--catalog", read.catalog, "the catalog synth was given for a CoBRA task");
  verify->add_option("OUTDIR", verify_dir, "the folder synth wrote")->required();

  modsynth::synth::GeneratorOptions gen;
  std::string gen_dir;
  int gen_count = 5, gen_infeasible = 0;
  bool gen_two_region = false;
  std::string gen_catalog = "dh";
  CLI::App* gen_tasks = app.add_subcommand(
      "gen-tasks", "Write feasible tasks made by random arms (Campos et al. Table I/II protocol)");
  gen_tasks->add_option("--catalog", gen_catalog, "catalog of the random arms")
      ->check(CLI::IsMember({"dh", "hebi-x"}))
      ->capture_default_str();
  gen_tasks->add_option("--dof", gen.dof, "joints (actuators) of the generating arm")->check(CLI::Range(1, 12));
  gen_tasks->add_option("--points", gen.points, "targets per task")->check(CLI::Range(1, 1000));
  gen_tasks->add_option("--spheres", gen.spheres, "sphere obstacles near the arm")->check(CLI::Range(0, 100));
  gen_tasks->add_option("--radius", gen.sphere_radius, "sphere radius (m)")->check(kFinitePositive);
  gen_tasks->add_option("--count", gen_count, "how many tasks")->check(CLI::Range(1, 10000));
  gen_tasks->add_option("--max-link", gen.max_link, "longest link of the random arm (m; at most 0.4 for hebi-x)")->check(finiteRange(0.2, 10.0));
  gen_tasks->add_flag("--tip-axes", gen.tip_axes, "each target also asks for the arm's tip axis there");
  gen_tasks->add_flag("--alphabet", gen.alphabet,
                      "hebi-x: the task searches 1..dof joints over X8-9, X5-9, X5-4 and links instead of "
                      "fixing the arm's modules");
  gen_tasks->add_flag("--brackets", gen.brackets, "with --alphabet: HEBI's light brackets are in the alphabet too");
  gen_tasks->add_flag("--base-grid", gen.base_grid,
                      "with --alphabet: the base on a 2 x 2 grid 0.4 m wide, turned 0 or 90 degrees (8 placements); "
                      "the arm stands at one of them");
  gen_tasks->add_option("--seed", gen.seed, "first random seed; task i uses seed + i")->check(kUnsigned64);
  gen_tasks->add_option("--time-limit", gen.time_limit, "solver.time_limit written into the tasks")
      ->check(kFinitePositive);
  gen_tasks->add_option("--infeasible", gen_infeasible,
                        "also add this many targets no arm reaches (into obstacles, beyond reach, behind a wall); "
                        "writes NAME.truth.json beside each task")
      ->check(CLI::Range(0, 100));
  gen_tasks->add_flag("--two-region", gen_two_region,
                      "targets on both sides of a wall, a base hole on each side (for multi-design); "
                      "--points per side");
  gen_tasks->add_option("-o,--out", gen_dir, "directory for the task files")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "modsynth: %s (see modsynth --help)\n", e.what());
    return kExitInput;
  }

  try {
    if (*check) return modsynth::cli::runCheck(task_file, read);
    if (*synth) return modsynth::cli::runSynth(sargs);
    if (*merge) return modsynth::cli::runMerge(margs);
    if (*verify) return modsynth::cli::runVerify(task_file, verify_dir, read);
    if (*batch) return modsynth::cli::runBatch(bargs);
    if (*gen_tasks) return modsynth::cli::runGenTasks(gen, gen_count, gen_dir, gen_infeasible, gen_two_region,
                                                         gen_catalog == "hebi-x");
  } catch (const modsynth::task::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitInput;
  } catch (const modsynth::geometry::MeshReadStopped& e) {
    std::fprintf(stderr, "modsynth: stopped while reading a mesh (%s); nothing written\n", e.what());
    return kExitStopped;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "modsynth: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}
