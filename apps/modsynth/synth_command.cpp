#include "synth_command.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "modsynth/io/result_files.hpp"
#include "modsynth/io/urdf_model.hpp"
#include "modsynth/io/urdf_writer.hpp"
#include "modsynth/plan/refine.hpp"
#include "modsynth/synth/synthesizer.hpp"
#include "modsynth/synth/waypoint_model.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/verify/design_check.hpp"

namespace modsynth::cli {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_cancel{false};
extern "C" void onInterrupt(int) { g_cancel.store(true); }

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const synth::Progress& p) {
    if (quiet_) return;
    if (!tty_ && p.elapsed - last_ < 1.0) return;  // plain lines at most once a second
    last_ = p.elapsed;
    const std::string line = fmt::format("dof {} | candidate {}/{} | seeds {} | best residual {:.3g} | {} | {:.1f} s",
                                         p.dof, p.candidate, p.candidates, p.seeds_started, p.best_cost, p.stage,
                                         p.elapsed);
    if (tty_) fmt::print(stderr, "\r\033[K{}", line);
    else fmt::print(stderr, "{}\n", line);
    shown_ = true;
  }
  void done() {
    if (tty_ && shown_) fmt::print(stderr, "\n");
  }

 private:
  bool quiet_, tty_, shown_ = false;
  double last_ = -1e9;
};

// The per-target table of synth and verify: a header and the five measured columns.
constexpr const char* kTargetHeader = "  {:>6} {:>12} {:>10} {:>12} {:>8}";
std::string targetColumns(const verify::TargetCheck& c) {
  return fmt::format("  {:>6} {:>12.2e} {:>10.3f} {:>12} {:>8.2f}", c.target, c.pose.position_error,
                     c.pose.angle_error_deg,
                     std::isfinite(c.pose.min_clearance) ? fmt::format("{:.4f}", c.pose.min_clearance) : "-",
                     c.pose.max_torque_ratio);
}

int threadCount(int requested) {
  return requested > 0 ? requested : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

int runSynth(const SynthArgs& args) {
  task::TaskSpec task = task::readTaskFile(args.task_file);
  synth::SynthOptions options = synth::optionsFromTask(task);
  if (args.seeds) options.seeds = *args.seeds;
  if (args.threads) options.threads = *args.threads;
  if (args.time_limit) options.time_limit = *args.time_limit;
  if (args.rng_seed) options.rng_seed = static_cast<std::uint64_t>(*args.rng_seed);
  if (args.planner) task.planning.planner = *args.planner;
  if (args.plan_time) task.planning.time_per_segment = *args.plan_time;
  plan::PlanOptions plan_options;
  plan::RefineOptions refine;
  refine.plan = task.planning.planner != "none";
  refine.max_rounds = task.planning.refine_rounds;
  refine.genetic_baseline = args.method == "ga";
  if (refine.plan) plan_options.planner = task.planning.planner;
  plan_options.time_per_segment = task.planning.time_per_segment;
  std::string why;
  if (!options.IsValid(&why) || !plan_options.IsValid(&why)) throw task::InputError("modsynth synth: " + why);
  try {
    synth::obstacleShapes(task);  // reads every mesh now (and caches its distance field)
  } catch (const std::runtime_error& e) {
    throw task::InputError(args.task_file + ": obstacles: " + e.what());
  }
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) throw task::InputError(args.out_dir + ": cannot create output directory: " + ec.message());

  g_cancel.store(false);
  std::signal(SIGINT, onInterrupt);
  plan::seedPlanner(options.rng_seed);
  ProgressLine progress(args.quiet);
  plan::PipelineResult result = plan::synthesizeAndPlan(
      task, options, plan_options, refine, [&](const synth::Progress& p) { progress(p); }, &g_cancel);
  progress.done();
  std::signal(SIGINT, SIG_DFL);
  synth::SynthSummary& summary = result.summary;
  if (!args.quiet)
    for (const auto& r : result.rounds)
      if (!r.added.empty())
        fmt::print(stderr, "round {}: {} segment(s) could not be connected; added {} via point(s), synthesizing again\n",
                   r.round, r.failed_segments, r.added.size());

  // Write each design, then check it from the written URDF alone.
  std::vector<io::DesignReport> reports;
  std::vector<bool> reached(task.targets.size(), false);
  bool verify_failed = false, trajectory_failed = false;
  for (std::size_t i = 0; i < summary.designs.size(); ++i) {
    const synth::Design& d = summary.designs[i];
    const std::string k = std::to_string(i + 1);
    io::UrdfOptions uo;
    uo.robot_name = task.name + "_design_" + k;
    uo.clearance = task.clearance;
    const std::string urdf = io::urdfText(d.chain, d.d, uo);
    const verify::DesignChecker checker(task, io::readUrdf(urdf), d.candidate.modules);
    io::DesignReport rep;
    rep.id = static_cast<int>(i + 1);
    rep.design = &d;
    const plan::PlannedTrajectory* traj = i < result.trajectories.size() ? &result.trajectories[i] : nullptr;
    rep.trajectory = traj;
    for (int t : d.reached) {
      const int original = result.original_target[t];
      if (original < 0) continue;  // a via point
      // The trajectory's row for the target: the same pose, possibly a 2 pi wrap of it.
      const Eigen::VectorXd& q = traj ? traj->states[traj->target_rows[t]] : d.waypoints[d.target_waypoint[t]];
      rep.checks.push_back(checker.checkTarget(original, q));
      rep.q.push_back(q);
      reached[original] = reached[original] || rep.checks.back().reached;
      verify_failed = verify_failed || !rep.checks.back().reached;
    }
    std::vector<Eigen::VectorXd> states = d.waypoints, poses;
    std::vector<double> times = plan::timeParametrize(d.waypoints, d.chain);
    for (int t = 0; t < static_cast<int>(d.target_waypoint.size()); ++t)
      if (result.original_target[t] >= 0)
        poses.push_back(traj ? traj->states[traj->target_rows[t]] : d.waypoints[d.target_waypoint[t]]);
    if (traj) {
      states = traj->states;
      times = traj->times;
      for (std::size_t s = 0; s + 1 < d.target_waypoint.size(); ++s) {
        rep.segment_from.push_back(result.original_target[s]);
        rep.segment_to.push_back(result.original_target[s + 1]);
      }
      rep.trajectory_clearance = checker.trajectoryClearance(states);
      rep.trajectory_checked = true;
      trajectory_failed = trajectory_failed || !traj->ok() || rep.trajectory_clearance < 0.0;
    }
    io::writeFileAtomically((fs::path(args.out_dir) / ("design_" + k + ".urdf")).string(), urdf);
    io::writeFileAtomically((fs::path(args.out_dir) / ("design_" + k + "_trajectory.csv")).string(),
                            io::trajectoryCsv(d.chain, states, times));
    io::writeFileAtomically((fs::path(args.out_dir) / ("design_" + k + ".svg")).string(),
                            io::designSvg(task, d, poses, states));
    reports.push_back(std::move(rep));
  }
  summary.unreached.clear();
  for (std::size_t t = 0; t < reached.size(); ++t)
    if (!reached[t]) summary.unreached.push_back(static_cast<int>(t));
  if (summary.status == synth::SynthStatus::Solved && (verify_failed || !summary.unreached.empty())) {
    // The solver's own rows said yes and the URDF says no: a bug, never a success.
    fmt::print(stderr, "modsynth: internal check failed: the written URDF does not reach every target\n");
    summary.status = synth::SynthStatus::Partial;
  }
  if (summary.status == synth::SynthStatus::Solved && trajectory_failed) summary.status = synth::SynthStatus::Partial;
  io::RunInfo run{threadCount(options.threads), options.rng_seed, g_cancel.load(), args.method};
  io::writeFileAtomically((fs::path(args.out_dir) / "result.json").string(),
                          io::resultJson(task, summary, reports, run, &result));

  fmt::print("task      {}\nstatus    {}\ntime      {:.2f} s ({} starts, {} reached every target, {} candidates)\n",
             task.name, synth::to_string(summary.status), summary.time_s, summary.seeds_started,
             summary.seeds_converged, summary.candidates_tried);
  for (const auto& rep : reports) {
    const auto& d = *rep.design;
    fmt::print("design {}  {} joints: {}\n", rep.id, d.chain.numJoints(), fmt::join(d.candidate.modules, " "));
    fmt::print(std::string(kTargetHeader) + "\n", "target", "pos err (m)", "angle (°)", "clearance", "torque");
    for (const auto& c : rep.checks) fmt::print("{}{}\n", targetColumns(c), c.reached ? "" : "  NOT REACHED");
    if (rep.trajectory) {
      int direct = 0, planned = 0, failed = 0;
      double plan_s = 0.0;
      for (const auto& s : rep.trajectory->segments) {
        direct += s.status == plan::SegmentStatus::Direct;
        planned += s.status == plan::SegmentStatus::Planned;
        failed += !s.ok();
        plan_s += s.seconds;
      }
      fmt::print("  trajectory: {} rows, {} segments direct, {} planned, {} failed ({:.2f} s); clearance {}\n",
                 rep.trajectory->states.size(), direct, planned, failed, plan_s,
                 std::isfinite(rep.trajectory_clearance) ? fmt::format("{:.4f} m", rep.trajectory_clearance) : "-");
    }
  }
  if (!result.task.targets.empty() && result.task.targets.size() > task.targets.size())
    fmt::print("via points added: {}\n", result.task.targets.size() - task.targets.size());
  if (!summary.unreached.empty()) fmt::print("unreached targets: {}\n", fmt::join(summary.unreached, ", "));
  fmt::print("written   {}\n", (fs::path(args.out_dir) / "result.json").string());
  return summary.status == synth::SynthStatus::Solved ? 0 : 3;
}

namespace {

// The joint columns of a trajectory CSV (`t,joint_1,...`), one state per row.
std::vector<Eigen::VectorXd> readTrajectory(const std::string& path, int joints) {
  std::ifstream in(path);
  if (!in) throw task::InputError(path + ": cannot open trajectory");
  std::string line;
  std::getline(in, line);  // header
  std::vector<Eigen::VectorXd> states;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(ss, cell, ',')) {
      try {
        values.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw task::InputError(path + ":" + std::to_string(row) + ": not a number: '" + cell + "'");
      }
    }
    if (static_cast<int>(values.size()) != joints + 1)
      throw task::InputError(path + ":" + std::to_string(row) + ": expected " + std::to_string(joints + 1) +
                             " columns, got " + std::to_string(values.size()));
    states.push_back(Eigen::Map<const Eigen::VectorXd>(values.data() + 1, joints));
  }
  return states;
}

}  // namespace

int runVerify(const std::string& task_file, const std::string& out_dir) {
  const task::TaskSpec task = task::readTaskFile(task_file);
  const fs::path result_path = fs::path(out_dir) / "result.json";
  std::ifstream in(result_path);
  if (!in) throw task::InputError(result_path.string() + ": cannot open result");
  nlohmann::json result;
  try {
    in >> result;
  } catch (const nlohmann::json::exception& e) {
    throw task::InputError(result_path.string() + ": not valid JSON: " + e.what());
  }
  std::vector<bool> reached(task.targets.size(), false);
  bool all_ok = true;
  try {
    for (const auto& d : result.at("designs")) {
      const std::string urdf = (fs::path(out_dir) / d.at("urdf").get<std::string>()).string();
      const verify::DesignChecker checker(task, io::readUrdfFile(urdf), d.at("modules").get<std::vector<std::string>>(),
                                          d.at("tip_link").get<std::string>());
      fmt::print("design {} ({})\n", d.at("id").get<int>(), urdf);
      fmt::print(std::string(kTargetHeader) + "  {}\n", "target", "pos err (m)", "angle (°)", "clearance", "torque",
                 "verdict");
      for (const auto& t : d.at("targets")) {
        const int i = t.at("target").get<int>();
        if (i < 0 || i >= static_cast<int>(task.targets.size()))
          throw task::InputError(result_path.string() + ": target index " + std::to_string(i) + " out of range");
        const auto qv = t.at("q").get<std::vector<double>>();
        const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(qv.data(), qv.size());
        const verify::TargetCheck c = checker.checkTarget(i, q);
        reached[i] = reached[i] || c.reached;
        all_ok = all_ok && c.reached;
        fmt::print("{}  {}\n", targetColumns(c), c.reached ? "ok" : "FAILED");
      }
      if (d.contains("trajectory")) {
        const std::string csv = (fs::path(out_dir) / d.at("trajectory").get<std::string>()).string();
        const auto states = readTrajectory(csv, checker.numJoints());
        const double clear = checker.trajectoryClearance(states);
        const bool ok = !(clear < 0.0);
        all_ok = all_ok && ok;
        fmt::print("  trajectory {}: {} rows, min clearance {} along the whole path: {}\n", csv, states.size(),
                   std::isfinite(clear) ? fmt::format("{:.4f} m", clear) : "- (no obstacles)", ok ? "ok" : "COLLIDES");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw task::InputError(result_path.string() + ": missing or malformed field: " + e.what());
  }
  const bool every = std::all_of(reached.begin(), reached.end(), [](bool b) { return b; });
  fmt::print("{}: {} of {} targets reached and verified\n", every && all_ok ? "ok" : "not verified",
             std::count(reached.begin(), reached.end(), true), reached.size());
  return every && all_ok ? 0 : 3;
}

int runGenTasks(synth::GeneratorOptions options, int count, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw task::InputError(dir + ": cannot create directory: " + ec.message());
  const std::uint64_t first = options.seed;
  for (int i = 0; i < count; ++i) {
    options.seed = first + static_cast<std::uint64_t>(i);
    const std::string name = options.spheres > 0
                                 ? fmt::format("gen-{}dof-{}pt-{}sph-r{:g}-s{}", options.dof, options.points,
                                               options.spheres, options.sphere_radius, options.seed)
                                 : fmt::format("gen-{}dof-{}pt-s{}", options.dof, options.points, options.seed);
    const auto t = synth::generateDhTask(options, name);
    const std::string path = (fs::path(dir) / (name + ".yaml")).string();
    io::writeFileAtomically(path, t.yaml);
    fmt::print("{}\n", path);
  }
  return 0;
}

}  // namespace modsynth::cli
