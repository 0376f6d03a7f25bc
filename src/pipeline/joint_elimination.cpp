#include "modsynth/pipeline/joint_elimination.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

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
  if (!base.free) {
    t.base.region.reset();
    t.base.position = base.position;
    t.base.rpy_deg = base.rpy / math::kDegToRad;
  }
  return t;
}

AssignedRun eliminateJoints(TaskSolver& solver, AssignedRun start, const EliminationOptions& options,
                            std::vector<results::EliminationStage>& stages) {
  const SolverContext& c = solver.context();
  AssignedRun current = std::move(start);
  const task::TaskSpec targets_task = subtask(c.task, current.targets);
  while (!c.termination.stop() && !current.run.summary.designs.empty()) {
    const synth::Design& arm = current.run.summary.designs.front();
    const int n = arm.chain.numJoints();
    if (n <= std::max(options.min_dof, 1)) break;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Eigen::VectorXd> q = targetAngles(current);
    // Every pair j, j + 1 merged and relaxed by the seeding stage; the lowest residual wins.
    results::EliminationStage best;
    std::optional<synth::SeedStart> best_seed;
    bool best_feasible = false;
    const task::TaskSpec fixed = fixedArmTask(targets_task, arm.candidate);
    for (int j = 0; j + 1 < n && !c.termination.stop(); ++j) {
      const auto merged = synth::mergeJoints(c.task.catalog, arm.chain, j);
      if (!merged || !withinStock(c.task, merged->modules)) continue;
      const model::Chain chain = model::buildChain(c.task.catalog, merged->modules, arm.candidate.chain_options);
      synth::SeedStart seed{merged->modules, "", synth::carryDesign(arm.chain, arm.d, chain, merged->origin), {}};
      for (const auto& qi : q) seed.q.push_back(synth::mergeAngles(qi, j));
      const synth::SeedResult relaxed = relax(fixed, c.scene, chain, seed.d, seed.q, c.termination);
      const double delta = toolResidual(fixed, chain, relaxed.d, relaxed.q);
      // A merged arm whose every row holds first, then the lowest residual.
      const auto rank = std::make_pair(!relaxed.feasible, delta);
      if (best_seed && rank >= std::make_pair(!best_feasible, best.residual_after_elimination)) continue;
      best_feasible = relaxed.feasible;
      best.merged = {j + 1, j + 2};
      best.modules_after = merged->modules;
      best.residual_at_merge = toolResidual(fixed, chain, seed.d, seed.q);
      best.residual_after_elimination = delta;
      best_seed = synth::SeedStart{merged->modules, "", relaxed.d, relaxed.q};
    }
    if (!best_seed) break;
    best.joints_before = n;
    best.joints_after = n - 1;
    best.modules_before = arm.candidate.modules;
    best.elimination_time_s = secondsSince(t0);

    // The merged arm re-solved in full, seeded from the elimination's result.
    const auto t1 = std::chrono::steady_clock::now();
    task::TaskSpec merged_task = fixedArmTask(c.task, arm.candidate);
    merged_task.robot.modules = best.modules_after;
    AssignedRun reduced = solver.solveFixed(merged_task, current.targets, *best_seed, options.one_round);
    best.reoptimization_time_s = secondsSince(t1);
    best.verified = verifiedFromUrdf(c.task, c.scene, reduced);
    if (!reduced.run.summary.designs.empty()) {
      const synth::Design& r = reduced.run.summary.designs.front();
      best.from_seed = r.from_seed;
      best.residual_after_reoptimization = toolResidual(targets_task, r.chain, r.d, targetAngles(reduced));
    }
    stages.push_back(best);
    if (!best.verified) break;
    current = std::move(reduced);
  }
  return current;
}

WarmStart warmStart(const task::TaskSpec& task, const std::string& folder) {
  const std::string file = folder + "/" + results::kResultJson;
  const results::Result earlier =
      results::parseResultJson(task::readTextFile(file, "the earlier result for --warm-start"), file);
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
    for (const auto& c : synth::enumerateCandidates(arm_task))
      if (c.base_label == d.base_placement) placed = c;
  } catch (const std::invalid_argument& e) {
    throw task::InputError(file + ": the earlier design does not fit this task's catalog: " + e.what());
  }
  if (!placed) throw task::InputError(file + ": the earlier base placement '" + d.base_placement + "' is not in this task");
  WarmStart out{fixedArmTask(task, *placed), {}, {}};
  const model::Chain chain = model::buildChain(task.catalog, d.modules, placed->chain_options);
  synth::SeedStart& seed = out.seed;
  seed.modules = d.modules;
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
