#include "modsynth/pipeline/joint_elimination.hpp"

#include <algorithm>
#include <climits>
#include <chrono>
#include <cmath>
#include <set>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/pipeline/pipeline.hpp"
#include "modsynth/pipeline/unreached_reason.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/synth/joint_merge.hpp"
#include "modsynth/synth/target_seeder.hpp"
#include "modsynth/task/input_error.hpp"
#include "modsynth/task/text_file.hpp"
#include "modsynth/urdf/urdf_writer.hpp"
#include "modsynth/verify/design_check.hpp"

namespace modsynth::pipeline {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The joint angles of each task target in a run (its NLP waypoints; via points left out).
std::vector<Eigen::VectorXd> targetAngles(const AssignedRun& a) {
  const synth::Design& d = a.run.summary.designs.front();
  std::vector<Eigen::VectorXd> q(a.targets.size());
  for (std::size_t t = 0; t < d.target_waypoint.size(); ++t) {
    const int original = a.run.original_target[t];
    const auto at = std::find(a.targets.begin(), a.targets.end(), original);
    if (original >= 0 && at != a.targets.end()) q[at - a.targets.begin()] = d.waypoints[d.target_waypoint[t]];
  }
  return q;
}

// `chain` relaxed from (d, q) by the seeding stage: least squares on the targets, the
// clearance and the torques (Algorithm 1's inner loop as an optimization).
synth::SeedResult relax(const task::TaskSpec& task, const scene::Scene& scene, const model::Chain& chain,
                        const Eigen::VectorXd& d, const std::vector<Eigen::VectorXd>& q,
                        const run::Termination& termination) {
  const constraints::WaypointModel model(chain, task, scene);
  const synth::TargetSeeder seeder(model);
  constraints::WaypointWorkspace ws(model);
  return seeder.run(d, q, ws, termination);
}

// Algorithm 1's residual (line 22): the squared tool position errors plus 1 - cos of
// the tool axis errors (targets with a tip axis or an orientation), over the targets.
double toolResidual(const task::TaskSpec& task, const model::Chain& chain, const Eigen::VectorXd& d,
                    const std::vector<Eigen::VectorXd>& q) {
  kinematics::ChainWorkspace ws(chain);
  double delta = 0.0;
  for (std::size_t i = 0; i < task.targets.size() && i < q.size(); ++i) {
    const task::Target& t = task.targets[i];
    kinematics::forwardKinematics(chain, ws, q[i], d);
    delta += (ws.p[chain.toolFrame()] - t.position).squaredNorm();
    std::optional<Eigen::Vector3d> axis = t.tip_axis;
    if (t.rpy_deg) axis = math::rotationFromRpyDeg(*t.rpy_deg).col(2);
    if (axis) delta += std::max(0.0, 1.0 - ws.R[chain.toolFrame()].col(2).dot(*axis));
  }
  return delta;
}

// Whether every target and the trajectory of `a` hold when checked from its URDF text
// (the checks `verify` makes on the written files).
bool verifiedFromUrdf(const task::TaskSpec& task, const scene::Scene& scene, const AssignedRun& a) {
  if (!a.solved() || a.run.summary.designs.empty()) return false;
  const synth::Design& d = a.run.summary.designs.front();
  const std::string urdf_text = urdf::urdfText(d.chain, d.d, designUrdfOptions(task, task.name + "_stage"));
  const verify::DesignChecker checker(task, scene, urdf::readUrdf(urdf_text), d.candidate.modules, urdf::kToolLink);
  const std::vector<Eigen::VectorXd> q = targetAngles(a);
  for (std::size_t i = 0; i < a.targets.size(); ++i)
    if (q[i].size() == 0 || !checker.checkTarget(a.targets[i], q[i]).reached) return false;
  for (const auto& traj : a.run.trajectories)
    if (!(checker.trajectoryClearance(traj.states) >= 0.0)) return false;
  return true;
}

bool withinStock(const task::TaskSpec& task, const std::vector<std::string>& modules) {
  for (const auto& [name, limit] : task.robot.stock)
    if (std::count(modules.begin(), modules.end(), name) > limit) return false;
  return true;
}

}  // namespace

task::TaskSpec fixedArmTask(const task::TaskSpec& task, const synth::Candidate& arm) {
  task::TaskSpec t = task;
  t.robot.modules = arm.modules;
  t.robot.dof.reset();
  t.robot.eliminate = false;
  const model::BasePlacement& base = arm.chain_options.base;
  t.base.grid.reset();
  t.base.label = arm.base_label;
  if (!base.free) {
    t.base.region.reset();
    t.base.position = base.position;
    t.base.rpy_deg = base.rpy / math::kDegToRad;
  }
  return t;
}

namespace {

struct Merge {
  bool feasible = false;  // the relaxed merged arm holds every row
  results::EliminationStage stage;
  synth::SeedStart seed;
};

// Every pair j, j + 1 of `current`'s arm merged and relaxed by the seeding stage, ranked:
// a merged arm whose every row holds first, then the lowest residual.
std::vector<Merge> rankedMerges(const SolverContext& c, const AssignedRun& current, const task::TaskSpec& targets_task) {
  const synth::Design& arm = current.run.summary.designs.front();
  const int n = arm.chain.numJoints();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Eigen::VectorXd> q = targetAngles(current);
  const task::TaskSpec fixed = fixedArmTask(targets_task, arm.candidate);
  std::vector<Merge> merges;
  for (int j = 0; j + 1 < n && !c.termination.stop(); ++j) {
    const auto merged = synth::mergeJoints(c.task.catalog, arm.chain, j);
    if (!merged || !withinStock(c.task, merged->modules)) continue;
    const model::Chain chain = model::buildChain(c.task.catalog, merged->modules, arm.candidate.chain_options);
    synth::SeedStart seed{merged->modules, arm.candidate.base_label, synth::carryDesign(arm.chain, arm.d, chain, merged->origin), {}, {}};
    for (const auto& qi : q) seed.q.push_back(synth::mergeAngles(qi, j));
    const synth::SeedResult relaxed = relax(fixed, c.scene, chain, seed.d, seed.q, c.termination);
    Merge m;
    m.feasible = relaxed.feasible;
    m.stage.joints_before = n;
    m.stage.joints_after = n - 1;
    m.stage.modules_before = arm.candidate.modules;
    m.stage.merged = {j + 1, j + 2};
    m.stage.modules_after = merged->modules;
    m.stage.residual_at_merge = toolResidual(fixed, chain, seed.d, seed.q);
    m.stage.residual_after_elimination = toolResidual(fixed, chain, relaxed.d, relaxed.q);
    m.seed = synth::SeedStart{merged->modules, arm.candidate.base_label, relaxed.d, relaxed.q, {}};
    merges.push_back(std::move(m));
  }
  std::stable_sort(merges.begin(), merges.end(), [](const Merge& a, const Merge& b) {
    return std::make_pair(!a.feasible, a.stage.residual_after_elimination) <
           std::make_pair(!b.feasible, b.stage.residual_after_elimination);
  });
  if (!merges.empty()) merges.front().stage.elimination_time_s = secondsSince(t0);
  return merges;
}

int joints(const AssignedRun& a) { return a.run.summary.designs.front().chain.numJoints(); }

// Depth first: the merged arms re-solved in full, best first, each seeded from its
// relaxed arm, until one verifies (residuals often tie, and the lowest is not always the
// arm that solves); from a verified one, on down. When that branch stops above the
// floor, the other merges are tried too, in rank order (not in the quick look): which
// pair goes first decides which smaller arms remain (Whitman's Fig. 9 task).
AssignedRun eliminateFrom(TaskSolver& solver, AssignedRun current, const EliminationOptions& options,
                          const task::TaskSpec& targets_task, std::vector<results::EliminationStage>& stages) {
  const SolverContext& c = solver.context();
  const int floor = std::max(options.min_dof, 1);
  if (c.termination.stop() || joints(current) <= floor) return current;
  std::vector<Merge> merges = rankedMerges(c, current, targets_task);
  const synth::Design& arm = current.run.summary.designs.front();
  std::optional<AssignedRun> best;
  std::set<std::vector<std::string>> drawn;  // module sequences whose drawn rounds ran (quick look)
  for (Merge& m : merges) {
    if (c.termination.stop() || (best && (joints(*best) <= floor || options.quick_rounds > 0))) break;
    const auto t1 = std::chrono::steady_clock::now();
    task::TaskSpec merged_task = fixedArmTask(c.task, arm.candidate);
    merged_task.robot.modules = m.stage.modules_after;
    // Quick: the drawn rounds of a module sequence are the same for every merge that
    // gives it (a DH arm's merges all do), so only its first merge draws them.
    std::optional<int> rounds;
    if (options.quick_rounds > 0) rounds = drawn.insert(m.stage.modules_after).second ? options.quick_rounds : 0;
    AssignedRun reduced = solver.solveFixed(merged_task, current.targets, m.seed, rounds);
    m.stage.reoptimization_time_s = secondsSince(t1);
    m.stage.verified = verifiedFromUrdf(c.task, c.scene, reduced);
    if (!reduced.run.summary.designs.empty()) {
      const synth::Design& r = reduced.run.summary.designs.front();
      m.stage.from_seed = r.from_seed;
      m.stage.residual_after_reoptimization = toolResidual(targets_task, r.chain, r.d, targetAngles(reduced));
    }
    stages.push_back(m.stage);
    if (!m.stage.verified) continue;
    AssignedRun below = eliminateFrom(solver, std::move(reduced), options, targets_task, stages);
    if (!best || joints(below) < joints(*best)) best = std::move(below);
  }
  return best ? std::move(*best) : current;
}

}  // namespace

AssignedRun eliminateJoints(TaskSolver& solver, AssignedRun start, const EliminationOptions& options,
                            std::vector<results::EliminationStage>& stages) {
  if (start.run.summary.designs.empty()) return start;
  const task::TaskSpec targets_task = subtask(solver.context().task, start.targets);
  return eliminateFrom(solver, std::move(start), options, targets_task, stages);
}

WarmStart warmStart(const task::TaskSpec& task, const std::string& folder) {
  const std::string file = folder + "/" + results::kResultJson;
  const results::Result earlier =
      results::parseResultJson(task::readTextFile(file, "the earlier result for --warm-start", task::FileLimits::result), file);
  if (earlier.designs.empty() || earlier.designs.front().targets.empty())
    throw task::InputError(file + ": the earlier result has no design that reaches a target");
  const results::DesignResult& d = earlier.designs.front();
  // The earlier arm on the same base placement (a grid's hole by its label).
  task::TaskSpec arm_task = task;
  arm_task.robot.modules = d.modules;
  arm_task.robot.dof.reset();
  arm_task.robot.eliminate = false;
  std::optional<synth::Candidate> placed;
  try {
    for (const auto& c : synth::enumerateCandidates(arm_task, INT_MAX))
      if (c.base_label == d.base_placement) placed = c;
  } catch (const std::invalid_argument& e) {
    throw task::InputError(file + ": the earlier design does not fit this task's catalog: " + e.what());
  }
  if (!placed) throw task::InputError(file + ": the earlier base placement '" + d.base_placement + "' is not in this task");
  WarmStart out{fixedArmTask(task, *placed), {}, {}};
  const model::Chain chain = model::buildChain(task.catalog, d.modules, placed->chain_options);
  synth::SeedStart& seed = out.seed;
  seed.modules = d.modules;
  seed.base_label = placed->base_label;
  seed.d = 0.5 * (chain.designLower() + chain.designUpper());
  for (int v = 0; v < chain.numDesign(); ++v)
    for (const auto& [name, value] : d.parameters)
      if (name == chain.design[v].name) seed.d[v] = std::clamp(value, chain.designLower()[v], chain.designUpper()[v]);
  // The same number of targets (one moved): each target's angles and every waypoint
  // from the earlier solution, when it had no via points. Else each target from the
  // earlier target nearest to it (one added or removed).
  const int T = static_cast<int>(task.targets.size());
  if (static_cast<int>(d.target_waypoints.size()) == T && static_cast<int>(d.targets.size()) == T) {
    for (const auto& w : d.waypoints) seed.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(w.data(), Eigen::Index(w.size())));
    for (const int k : d.target_waypoints)
      if (k >= 0 && k < static_cast<int>(seed.waypoints.size())) seed.q.push_back(seed.waypoints[k]);
    if (static_cast<int>(seed.q.size()) == T) {
      out.detail = "design 1 of " + folder + ": " + std::to_string(d.dof) + " joints, every waypoint";
      return out;
    }
    seed.q.clear();
    seed.waypoints.clear();
  }
  for (const auto& target : task.targets) {
    const results::TargetResult* nearest = nullptr;
    for (const auto& t : d.targets)
      if (static_cast<int>(t.q.size()) == chain.numJoints() &&
          (!nearest || (t.tool_position - target.position).norm() < (nearest->tool_position - target.position).norm()))
        nearest = &t;
    if (!nearest) throw task::InputError(file + ": the earlier design's joint angles do not fit its modules");
    seed.q.push_back(Eigen::Map<const Eigen::VectorXd>(nearest->q.data(), Eigen::Index(nearest->q.size())));
  }
  out.detail = "design 1 of " + folder + ": " + std::to_string(d.dof) + " joints";
  return out;
}

}  // namespace modsynth::pipeline
