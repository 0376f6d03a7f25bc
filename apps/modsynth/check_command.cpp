#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/model/carried_mass.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/model/joint_range.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::cli {
namespace {

std::string vec(const Eigen::Vector3d& v) { return fmt::format("[{:g}, {:g}, {:g}]", v[0], v[1], v[2]); }

std::string robotLine(const task::TaskSpec& t) {
  const std::string limits = model::isLimited(t.robot.joint_limits)
                                 ? fmt::format(", joints within [{:g}, {:g}] rad", t.robot.joint_limits.min,
                                               t.robot.joint_limits.max)
                                 : "";
  std::string limits_and_loads = limits;
  std::vector<std::string> loads;
  for (const auto& m : t.catalog.modules) {
    const double kg = model::maxCarriedMass(m, t.robot.max_carried_mass);
    if (std::isfinite(kg)) loads.push_back(fmt::format("{} {:g} kg", m.name, kg));
  }
  if (!loads.empty()) limits_and_loads += fmt::format(", carrying at most: {}", fmt::join(loads, ", "));
  if (!t.robot.modules.empty()) {
    // The chain synth will solve, base variables included.
    const model::Chain chain = model::buildChain(t.catalog, t.robot.modules, synth::chainOptions(t));
    return fmt::format("{} ({} joints, {} design variables){}", fmt::join(t.robot.modules, " "), chain.numJoints(),
                       chain.numDesign(), limits_and_loads);
  }
  std::vector<std::string> alphabet = t.robot.alphabet;
  if (alphabet.empty())
    for (const auto& m : t.catalog.modules) alphabet.push_back(m.name);
  std::string s = fmt::format("search over {}..{} joints from {{{}}}", t.robot.dof->min, t.robot.dof->max,
                              fmt::join(alphabet, ", "));
  if (!t.robot.stock.empty()) {
    std::vector<std::string> stock;
    for (const auto& [name, n] : t.robot.stock) stock.push_back(fmt::format("{} x{}", name, n));
    s += fmt::format(", stock {}", fmt::join(stock, ", "));
  }
  if (t.robot.any_order) s += ", actuators in any order";
  return s + limits_and_loads;
}

std::string baseLine(const task::BaseSpec& b) {
  if (b.region)
    return fmt::format("free in the box {} .. {}, rpy_deg {}", vec(b.region->first), vec(b.region->second),
                       vec(b.rpy_deg));
  if (b.grid)
    return fmt::format("grid of {} x {} positions x {} yaw angles ({} placements)", b.grid->x.size(),
                       b.grid->y.size(), b.grid->yaw_deg.size(),
                       b.grid->x.size() * b.grid->y.size() * b.grid->yaw_deg.size());
  return fmt::format("fixed at {}, rpy_deg {}", vec(b.position), vec(b.rpy_deg));
}

// Per number of joints of a module search: its candidates and how they are searched.
std::string levelsLine(const task::TaskSpec& t) {
  std::vector<std::string> levels;
  for (const int dof : synth::candidateLevels(t)) {
    if (const auto raced = synth::racedCandidates(t, dof)) {
      levels.push_back(fmt::format("{}: {}", dof, raced->size()));
      continue;
    }
    // Counted up to the race's limit only: a level past it may not fit in memory.
    const int limit = task::SolverSettings::kRaceLimit;
    const auto listed = synth::levelCandidates(t, dof, limit);
    levels.push_back(fmt::format("{}: {} (genetic search)", dof,
                                 listed ? std::to_string(listed->size()) : fmt::format("more than {}", limit)));
  }
  return fmt::format("candidates by joints {}", fmt::join(levels, ", "));
}

// "position 0.001 m, angle 1 deg; the search keeps 0.9 of each": a range when the
// targets differ, and the margin the solver's rows leave for the files' rounding.
std::string toleranceLine(const task::TaskSpec& t) {
  if (t.targets.empty()) return "-";
  auto range = [&](auto of) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& target : t.targets) lo = std::min(lo, of(target)), hi = std::max(hi, of(target));
    return lo == hi ? fmt::format("{:g}", lo) : fmt::format("{:g} .. {:g}", lo, hi);
  };
  const constraints::Margins margins;
  const std::string kept = margins.position == margins.angle
                               ? fmt::format("{:g} of each", margins.position)
                               : fmt::format("{:g} and {:g}", margins.position, margins.angle);
  return fmt::format("position {} m, angle {} deg; the search keeps {}",
                     range([](const task::Target& x) { return x.tolerance.position; }),
                     range([](const task::Target& x) { return x.tolerance.angle_deg; }), kept);
}

}  // namespace

std::string taskSummary(const task::TaskSpec& t) {
  int with_axis = 0, with_rpy = 0;
  for (const auto& target : t.targets) {
    with_axis += target.tip_axis.has_value();
    with_rpy += target.rpy_deg.has_value();
  }
  std::map<std::string, int> kinds;
  for (const auto& o : t.obstacles) ++kinds[task::to_string(o.type)];
  std::vector<std::string> obstacle_kinds;
  for (const auto& [k, n] : kinds) obstacle_kinds.push_back(fmt::format("{} {}", n, k));

  std::string out;
  out += fmt::format("task        {} ({})\n", t.name, t.file);
  out += fmt::format("catalog     {} ({} modules)\n", t.catalog.name, t.catalog.modules.size());
  if (!t.catalog.module_set_file.empty()) {
    std::size_t capsules = 0;
    for (const auto& m : t.catalog.modules)
      for (const auto& st : m.steps) capsules += st.capsules.size();
    out += fmt::format("            a Timor module set ({}); its bodies' collision geometry held by {} capsules "
                       "(at least the clearance below thick)\n",
                       t.catalog.module_set_file, capsules);
    for (const auto& line : t.catalog.left_out) out += "            " + line + "\n";
  }
  out += fmt::format("robot       {}\n", robotLine(t));
  if (t.robot.modules.empty()) out += fmt::format("            {}\n", levelsLine(t));
  out += fmt::format("link length {:g} .. {:g} m\n", t.link_length.min, t.link_length.max);
  out += fmt::format("base        {}\n", baseLine(t.base));
  out += fmt::format("targets     {} ({} with tip axis, {} with full orientation), {} waypoints between each\n",
                     t.targets.size(), with_axis, with_rpy, t.waypoints_per_target);
  out += fmt::format("tolerance   {}\n", toleranceLine(t));
  out += fmt::format("obstacles   {}{}\n", t.obstacles.size(),
                     obstacle_kinds.empty() ? "" : fmt::format(" ({})", fmt::join(obstacle_kinds, ", ")));
  out += fmt::format("clearance   {:g} m, payload {:g} kg, gravity {}\n", t.clearance, t.payload, vec(t.gravity));
  const bool by_effort = t.solver.rank == task::SolverSettings::Rank::Effort;
  out += fmt::format("solver      {} seeds, time limit {:g} s, rng_seed {}, threads {}{}\n", t.solver.seeds,
                     t.solver.time_limit, t.solver.rng_seed,
                     t.solver.threads == 0 ? std::string("every usable core") : std::to_string(t.solver.threads),
                     t.solver.keep > 1 || by_effort
                         ? fmt::format(", keep {} ranked by {}", t.solver.keep, by_effort ? "effort" : "objective")
                         : "");
  out += fmt::format(
      "planning    {}, {} iterations per segment (at most {:g} s each), {} designs planned per search, {} refine "
      "rounds\n",
      task::to_string(t.planning.planner), t.planning.iterations_per_segment, t.planning.time_per_segment,
      t.planning.design_attempts, t.planning.refine_rounds);
  out += fmt::format("motion      time-optimal within speed, acceleration and {} torque (inverse dynamics)\n",
                     t.planning.torque_limit == task::TorqueLimit::Peak ? "peak" : "continuous");
  out += fmt::format("infeasible  {}\n", task::to_string(t.on_infeasible));
  if (t.cobra) {
    std::vector<std::string> goals;
    for (std::size_t i = 0; i < t.cobra->goal_ids.size(); ++i) goals.push_back(fmt::format("{} -> {}", t.cobra->goal_ids[i], i));
    out += fmt::format("cobra       task {}, time step {:g} s; goals as targets: {}\n", t.cobra->id, t.cobra->time_step,
                       fmt::join(goals, ", "));
    for (const auto& p : t.cobra->pauses)
      out += fmt::format("            goal {}: a pause of {:g} s {}\n", p.id, p.duration,
                         p.after < 0 ? std::string("before target 0") : fmt::format("after target {}", p.after));
    for (const auto& r : t.cobra->returns)
      out += fmt::format("            goal {}: target {} is reached in the joint state of target {}\n",
                         t.cobra->goal_ids.at(r.target), r.target, r.to);
    out += "            each tolerance met as the largest ball inside its intervals; the arm rests at every goal\n";
  }
  return out;
}

int runCheck(const std::string& task_file, const task::ReadOptions& read) {
  const auto task = task::readTaskFile(task_file, read);
  const scene::Scene scene(task);  // every mesh is read and checked, errors at its line
  synth::checkRaceFits(task);      // as synth refuses it
  fmt::print("{}", taskSummary(task));
  fmt::print("ok: {} is a valid task\n", task_file);
  return 0;
}

}  // namespace modsynth::cli
