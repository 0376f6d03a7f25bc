// `modsynth synth --shard I/N -o PART` and `modsynth merge PART... -o OUTDIR`
// (docs/RESULT_FORMAT.md, "Shards of one search").
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "console.hpp"
#include "modsynth/batch/batch_runner.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/synth/round_store.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"
#include "modsynth/task/task_reader.hpp"
#include "signals.hpp"

namespace modsynth::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kShardFormat = "modsynth shard 1";
constexpr const char* kShardJson = "shard.json";
constexpr const char* kRoundsBin = "rounds.bin";

template <typename T>
json optional(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

template <typename T>
std::optional<T> optional(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<T>();
}

// A catalog file by its absolute path, so the merge finds it from any folder.
std::string catalogOf(const std::string& catalog) {
  std::error_code ec;
  return !catalog.empty() && fs::is_regular_file(catalog, ec) ? fs::absolute(catalog).lexically_normal().string()
                                                              : catalog;
}

// The flags that shape a search's answer: the merge runs with the shards' own.
json shapingFlags(const SynthArgs& a) {
  return {{"seeds", optional(a.seeds)},     {"rng_seed", optional(a.rng_seed)},
          {"time_limit", optional(a.time_limit)}, {"planner", optional(a.planner)},
          {"plan_time", optional(a.plan_time)},   {"plan_iterations", optional(a.plan_iterations)},
          {"method", a.method},                   {"files", a.files},
          {"catalog", catalogOf(a.read.catalog)}};
}

void applyShapingFlags(const json& j, SynthArgs& a) {
  a.seeds = optional<int>(j.at("seeds"));
  a.rng_seed = optional<std::uint64_t>(j.at("rng_seed"));
  a.time_limit = optional<double>(j.at("time_limit"));
  a.planner = optional<std::string>(j.at("planner"));
  a.plan_time = optional<double>(j.at("plan_time"));
  a.plan_iterations = optional<int>(j.at("plan_iterations"));
  a.method = j.at("method").get<std::string>();
  a.files = j.at("files").get<std::string>();
  a.read.catalog = j.value("catalog", std::string());
}

struct Part {
  std::string folder;
  json header;
  int index = 0, count = 1;
};

Part readPart(const std::string& folder) {
  const std::string what = (fs::path(folder) / kShardJson).string();
  Part p{folder, {}, 0, 1};
  try {
    p.header = json::parse(task::readFolderFile(folder, kShardJson, "shard header", task::FileLimits::result));
    if (p.header.at("format").get<std::string>() != kShardFormat) throw task::InputError(what + ": format: expected '" + kShardFormat + "'");
    p.index = p.header.at("shard").at("index").get<int>();
    p.count = p.header.at("shard").at("count").get<int>();
    p.header.at("task").get<std::string>();
    p.header.at("task_hash").get<std::string>();
    SynthArgs probe;
    applyShapingFlags(p.header.at("flags"), probe);
  } catch (const json::exception&) {
    throw task::InputError(what + ": not a shard header written by modsynth synth --shard");
  }
  if (p.count < 1 || p.index < 0 || p.index >= p.count)
    throw task::InputError(what + ": shard: expected 0 <= index < count");
  return p;
}

}  // namespace

int runShardPart(const SynthArgs& args, const task::TaskSpec& task, const std::string& task_text,
                 pipeline::Options options) {
  const auto [index, count] = batch::shardOf(args.shard);
  if (options.eliminate || !options.warm_start.empty())
    throw task::InputError("modsynth synth: --shard: a search with joint elimination (robot.eliminate, --eliminate) "
                           "or a warm start is not sharded");
  options.synth.shard = synth::ShardSlice{index, count};
  options.synth.store = std::make_shared<synth::RoundStore>();
  results::OutputFolder folder(args.out_dir);  // refuses a folder it may not replace, before the search
  const std::string task_path = fs::absolute(args.task_file).lexically_normal().string();

  const run::Termination termination(args.time_limit.value_or(task.solver.time_limit), &installStopHandlers());
  ProgressLine progress(args.quiet);
  const pipeline::ShardReport report =
      pipeline::runShard(task, options, [&](const run::Progress& p) { progress(p); }, termination);
  progress.done();
  const json header = {{"format", kShardFormat},
                       {"task", task_path},
                       {"task_hash", results::contentHash(task_text)},
                       {"shard", {{"index", index}, {"count", count}}},
                       {"flags", shapingFlags(args)},
                       {"rounds", options.synth.store->size()},
                       {"stopped", report.stopped},
                       {"time_s", report.time_s}};
  folder.write(kRoundsBin, options.synth.store->encode());
  folder.write(kShardJson, header.dump(2) + "\n");
  folder.commit();
  fmt::print("shard     {}/{} of {}: {} rounds recorded{} in {:.2f} s\nwritten   {}\nnext      modsynth merge PART... -o OUTDIR (every shard's part)\n",
             index, count, task.name, options.synth.store->size(),
             report.stopped ? " (stopped: the merge runs the rest)" : "", report.time_s,
             (fs::path(args.out_dir) / kShardJson).string());
  return report.stopped ? 3 : 0;
}

int runMerge(const MergeArgs& args) {
  std::vector<Part> parts;
  for (const std::string& folder : args.parts) parts.push_back(readPart(folder));
  const Part& first = parts.front();
  std::map<int, const Part*> by_index;
  for (const Part& p : parts) {
    const std::string what = (fs::path(p.folder) / kShardJson).string();
    for (const char* key : {"task", "task_hash", "flags"})
      if (p.header.at(key) != first.header.at(key))
        throw task::InputError(what + ": " + key + ": another search than " + first.folder + "'s");
    if (p.count != first.count)
      throw task::InputError(what + ": shard: " + std::to_string(p.count) + " shards, " + first.folder + " says " +
                             std::to_string(first.count));
    if (!by_index.emplace(p.index, &p).second)
      throw task::InputError(what + ": shard " + std::to_string(p.index) + " is given twice");
  }
  for (int i = 0; i < first.count; ++i)
    if (!by_index.count(i))
      throw task::InputError(fmt::format("modsynth merge: shard {}/{} is missing (every shard's part is needed)", i,
                                         first.count));
  SynthArgs sargs;
  sargs.task_file = first.header.at("task").get<std::string>();
  const std::string task_text = task::readTextFile(sargs.task_file, "task file", task::FileLimits::task);
  if (results::contentHash(task_text) != first.header.at("task_hash").get<std::string>())
    throw task::InputError(sargs.task_file + ": the task file changed since the shards ran");
  applyShapingFlags(first.header.at("flags"), sargs);
  sargs.out_dir = args.out_dir;
  sargs.threads = args.threads;
  sargs.quiet = args.quiet;
  const task::TaskSpec task = task::readTaskText(task_text, sargs.task_file, sargs.read);  // the bytes the hash was of
  pipeline::Options options = synthOptions(sargs, task);
  auto store = std::make_shared<synth::RoundStore>();
  for (const Part& p : parts) {
    const std::string what = (fs::path(p.folder) / kRoundsBin).string();
    synth::RoundStore rounds;
    try {
      rounds = synth::RoundStore::decode(
          task::readFolderFile(p.folder, kRoundsBin, "shard rounds", task::FileLimits::motion), what);
    } catch (const std::runtime_error& e) {
      throw task::InputError(e.what());
    }
    if (!store->add(rounds)) throw task::InputError(what + ": a round other shards recorded otherwise");
  }
  options.synth.store = store;
  return synthesize(sargs, task, options);
}

}  // namespace modsynth::cli
