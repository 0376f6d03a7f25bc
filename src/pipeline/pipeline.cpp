#include "modsynth/pipeline/pipeline.hpp"

#include <memory>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/hrdf/hrdf_writer.hpp"
#include "modsynth/kinematics/chain_dynamics.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/pipeline/folder_check.hpp"
#include "modsynth/pipeline/joint_elimination.hpp"
#include "modsynth/pipeline/task_solver.hpp"
#include "modsynth/results/cobra_solution.hpp"
#include "modsynth/results/design_svg.hpp"
#include "modsynth/results/design_view.hpp"
#include "modsynth/results/output_folder.hpp"
#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/plan/time_scaling.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/multistart_search.hpp"
#include "modsynth/urdf/urdf_model.hpp"
#include "modsynth/urdf/urdf_writer.hpp"

namespace modsynth::pipeline {

const char* to_string(Method method) { return method == Method::Ga ? "ga" : "nlp"; }

std::optional<ExtraFiles> extraFilesFromString(const std::string& text) {
  if (text == "all") return ExtraFiles{};
  ExtraFiles out{false, false, false, false};
  if (text == "checked") return out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string word = text.substr(at, comma - at);
    if (word == "svg") out.picture = true;
    else if (word == "html") out.view = true;
    else if (word == "hrdf") out.hrdf = true;
    else if (word == "parts") out.parts = true;
    else return std::nullopt;
    at = comma + 1;
  }
  return out;
}

bool Options::IsValid(std::string* why) const {
  if (out_dir.empty()) return *why = "no output folder", false;
  if (refine.max_rounds < 0) return *why = "refine rounds must be >= 0", false;
  if (!(refine.via_tolerance > 0.0)) return *why = "via tolerance must be > 0", false;
  return synth.IsValid(why) && ga.IsValid(why) && plan.IsValid(why);
}

urdf::UrdfOptions designUrdfOptions(const task::TaskSpec& task, const std::string& robot_name) {
  urdf::UrdfOptions uo;
  uo.robot_name = robot_name;
  uo.clearance = task.clearance;
  uo.peak_effort = task.planning.torque_limit == task::TorqueLimit::Peak;
  for (const auto& o : task.obstacles)
    if (task::isPlane(o)) uo.planes.emplace_back(task::planeNormal(o), task::planeOffset(o));
  return uo;
}

Options optionsFromTask(const task::TaskSpec& task) {
  Options o;
  o.synth = synth::optionsFromTask(task);
  o.plan = plan::planOptionsFromTask(task);
  o.refine.plan = task.planning.planner != task::PlannerKind::None;
  o.refine.max_rounds = task.planning.refine_rounds;
  o.synth.accept_attempts = task.planning.design_attempts;
  o.eliminate = task.robot.eliminate;
  return o;
}

namespace {

// Why a segment that was not made is lost to torque, when it is: the static torque its
// intended path (the NLP's waypoints from `from` to `to`) needs, where it is more than
// the planner allows (constraints::Margins::torque); empty otherwise.
std::string torqueReason(const synth::Design& design, const Eigen::Vector3d& gravity, int from, int to) {
  const model::Chain& chain = design.chain;
  const std::vector<Eigen::VectorXd>& waypoints = design.waypoints;
  const kinematics::ChainDynamics dynamics(chain, design.d, gravity);
  const double allowed = constraints::Margins{}.torque;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(chain.numJoints());
  double worst = 0.0;
  int joint = -1;
  for (int w = from; w < to; ++w) {
    const Eigen::VectorXd step = waypoints[w + 1] - waypoints[w];
    const int n = std::max(1, static_cast<int>(std::ceil(step.cwiseAbs().maxCoeff() / (0.5 * M_PI / 180.0))));
    for (int i = 0; i <= n; ++i) {
      const Eigen::VectorXd tau = dynamics.torques(waypoints[w] + step * (double(i) / n), zero, zero);
      for (int j = 0; j < chain.numJoints(); ++j)
        if (chain.joints[j].continuous_torque > 0.0 && std::abs(tau[j]) / chain.joints[j].continuous_torque > worst)
          worst = std::abs(tau[j]) / chain.joints[j].continuous_torque, joint = j;
    }
  }
  if (joint < 0 || worst <= allowed) return "";
  return fmt::format("torque: the path through the waypoints needs {:.3f} of {}'s continuous torque (the planner "
                     "allows {:g})",
                     worst, chain.joints[joint].name, allowed);
}

// Where the arm's base is: the frame after the motions no module made (the placement).
Eigen::Isometry3d basePose(const model::Chain& chain, const Eigen::VectorXd& d) {
  kinematics::ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(chain.numJoints()), d);
  int f = 0;
  while (f < static_cast<int>(chain.motions.size()) && chain.motions[f].module < 0) ++f;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ws.R[f];
  T.translation() = ws.p[f];
  return T;
}

// Writes design `i` of `run` as design_K (K = `k`).
// Returns its entry in result.json before the check fills in figures.
// `elapsed`: the run's time so far, a CoBRA solution's computationTime.
results::DesignResult writeDesign(const task::TaskSpec& task, const scene::Scene& scene, const RefinedRun& run, std::size_t i,
                          int k, const ExtraFiles& extras, double elapsed, results::OutputFolder& folder) {
  const synth::Design& d = run.summary.designs[i];
  const plan::PlannedTrajectory* traj = i < run.trajectories.size() ? &run.trajectories[i] : nullptr;
  results::DesignResult e;
  e.id = k;
  e.dof = d.chain.numJoints();
  e.modules = d.candidate.modules;
  for (int v = 0; v < d.chain.numDesign(); ++v) e.parameters.emplace_back(d.chain.design[v].name, d.d[v]);
  e.urdf = results::designUrdfName(k);
  for (const auto& j : d.chain.joints) e.joint_names.push_back(j.name);
  e.tip_link = urdf::kToolLink;
  e.trajectory = results::designTrajectoryName(k);
  if (extras.picture) e.picture = results::designPictureName(k);
  if (extras.parts) e.parts_file = results::designPartsName(k);
  e.parts = results::partsList(d.chain, d.d);
  e.objective = d.objective;
  e.base_placement = d.candidate.base_label;
  e.nlp = {synth::to_string(d.nlp_status), d.ipopt_status, d.optimized, d.path_holds};
  for (const auto& w : d.waypoints) e.waypoints.emplace_back(w.data(), w.data() + w.size());
  e.target_waypoints = d.target_waypoint;

  // The joint angles of target t: its row of the trajectory (possibly a 2 pi wrap of
  // the NLP's waypoint: the same pose).
  auto targetQ = [&](int t) -> const Eigen::VectorXd& {
    return traj ? traj->states[traj->target_rows[t]] : d.waypoints[d.target_waypoint[t]];
  };
  for (int t : d.reached) {
    const int original = run.original_target[t];
    if (original < 0) continue;  // a via point
    const Eigen::VectorXd& q = targetQ(t);
    results::TargetResult tr;
    tr.target = original;
    tr.q.assign(q.data(), q.data() + q.size());
    e.targets.push_back(tr);
  }
  std::vector<Eigen::VectorXd> poses;  // the arm at each task target it reaches
  std::vector<int> pose_targets;
  for (int t : d.reached)
    if (run.original_target[t] >= 0) poses.push_back(targetQ(t)), pose_targets.push_back(run.original_target[t]);
  const std::vector<Eigen::VectorXd>& states = writtenPath(d, traj);
  const plan::TimedPath timed = writtenMotion(d, traj, task);
  results::TrajectoryRows rows{timed.t, timed.q, timed.qd, timed.qdd};
  e.motion.file = results::designMotionName(k);
  e.motion.timing_s = timed.seconds;
  if (traj) {
    for (std::size_t s = 0; s < traj->segments.size(); ++s) {
      const plan::SegmentPlan& sp = traj->segments[s];
      e.segments.push_back({run.original_target[s], run.original_target[s + 1], plan::to_string(sp.status),
                            static_cast<int>(sp.path.size()), sp.seconds, sp.states_checked, ""});
      if (!sp.ok() && !sp.stopped)
        e.segments.back().reason = torqueReason(d, task.gravity, d.target_waypoint[s], d.target_waypoint[s + 1]);
    }
  }
  e.trajectory_rows = static_cast<int>(rows.q.size());

  const std::string urdf_text =
      urdf::urdfText(d.chain, d.d, designUrdfOptions(task, task.name + "_design_" + std::to_string(k)));
  folder.write(e.urdf, urdf_text);
  folder.write(e.trajectory, results::trajectoryCsv(e.joint_names, rows));
  folder.write(e.motion.file, results::motionCsv(e.joint_names, rows));
  if (extras.picture) folder.write(e.picture, results::designSvg(task, scene, d.chain, d.d, pose_targets, poses, states));
  if (extras.parts)
    folder.write(e.parts_file, results::partsText(e.parts, fmt::format("{}, design {}: {}", task.name, k,
                                                                       fmt::join(d.candidate.modules, " "))));
  // The task targets the motion reaches, in its order, and the row of each: for the view
  // and the CoBRA solution.
  std::vector<int> reached_targets, reached_rows;
  for (int t = 0; t < static_cast<int>(d.target_waypoint.size()); ++t) {
    if (run.original_target[t] < 0 || std::find(d.reached.begin(), d.reached.end(), t) == d.reached.end()) continue;
    reached_targets.push_back(run.original_target[t]);
    reached_rows.push_back(timed.vertex_row[traj ? traj->target_rows[t] : d.target_waypoint[t]]);
  }
  if (extras.view && results::designViewAvailable()) {
    // The view draws the URDF as written, so it shows what a URDF reader gets.
    const urdf::UrdfModel robot = urdf::readUrdf(urdf_text);
    results::ViewInput view;
    view.title = fmt::format("{}, design {}: {}", task.name, k, fmt::join(d.candidate.modules, " "));
    view.robot = &robot;
    view.tool_link = urdf::kToolLink;
    view.rows = &rows;
    view.targets = reached_targets;
    view.target_rows = reached_rows;
    e.view = results::designHtmlName(k);
    folder.write(e.view, results::designHtml(task, scene, view));
  }
  if (task.cobra) {
    results::CobraSolutionInput cobra;
    cobra.task = &*task.cobra;
    cobra.modules = d.candidate.modules;
    cobra.catalog = &task.catalog;
    cobra.base_pose = basePose(d.chain, d.d);
    cobra.rows = &rows;
    cobra.goal_targets = reached_targets;
    cobra.goal_rows = reached_rows;
    cobra.computation_time = elapsed;
    e.cobra_solution = results::designCobraName(k);
    folder.write(e.cobra_solution, results::cobraSolutionJson(cobra));
  }
  if (const auto hrdf = extras.hrdf ? hrdf::hrdfText(task.catalog, d.chain, d.d, task.name + ", design " + std::to_string(k))
                                    : std::nullopt) {
    e.hrdf = results::designHrdfName(k);
    folder.write(e.hrdf, *hrdf);
  }
  return e;
}

// What happened, from what was verified (docs/RESULT_FORMAT.md, "status"): solved is
// one run whose design 1 does everything (with solver.keep the others rank below it;
// the several designs of a cover are several runs); nothing reached is infeasible only
// when a check proves a target out of every design's reach, a timeout when the clock or
// a signal stopped the run, and else the search spent its own budgets.
results::Status statusOf(const FolderVerdict& verdict, bool one_run, bool first_solves, bool proved, bool stopped) {
  if (one_run && first_solves) return results::Status::Solved;
  if (verdict.reachedCount() > 0) return results::Status::Partial;
  if (proved) return results::Status::Infeasible;
  return stopped ? results::Status::Timeout : results::Status::Exhausted;
}

// A proof that `target` is out of reach from the searches: one that had it found every
// candidate of every level skipped, a part fixed to the world (the base) being inside an
// obstacle, so no start could be made.
std::optional<UnreachedReason> baseInObstacle(const std::vector<results::SearchResult>& searches, int target) {
  for (const auto& s : searches) {
    if (std::find(s.targets.begin(), s.targets.end(), target) == s.targets.end() || s.levels.empty() ||
        s.skipped.empty())
      continue;
    if (!std::all_of(s.levels.begin(), s.levels.end(), [](const auto& l) { return l.outcome == "skipped"; })) continue;
    const results::SkippedResult& k = s.skipped.front();
    UnreachedReason r;
    r.target = target;
    r.reason = "base-in-obstacle";
    r.proved = true;
    r.detail = fmt::format("every candidate has a part no joint moves inside an obstacle (the first: {} of {}, "
                           "{:.4f} m too close to obstacle {})",
                           k.part, fmt::join(k.modules, " "), k.shortfall, k.obstacle);
    return r;
  }
  return std::nullopt;
}

// The quick look for a smaller arm after a warm start: rounds of drawn starts per merged
// module sequence (EliminationOptions::quick_rounds). With 1, a moved-target pair of
// bench/ELIMINATION.md once kept 3 joints where a cold search found 2.
constexpr int kWarmStartRounds = 3;

std::unique_ptr<synth::SearchStrategy> strategyOf(const Options& options) {
  if (options.method == Method::Ga) return std::make_unique<synth::GeneticSearch>(options.ga);
  return std::make_unique<synth::MultistartSearch>();
}

// The targets no check proves out of reach.
std::vector<int> openTargets(const task::TaskSpec& task, const std::vector<UnreachedReason>& proved) {
  std::vector<int> open;
  for (int t = 0; t < static_cast<int>(task.targets.size()); ++t)
    if (std::none_of(proved.begin(), proved.end(), [&](const auto& p) { return p.target == t; })) open.push_back(t);
  return open;
}

}  // namespace

ShardReport runShard(const task::TaskSpec& task, const Options& options, const run::ProgressFn& progress,
                     const run::Termination& termination) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("pipeline options: " + why);
  if (!options.synth.shard || options.eliminate || !options.warm_start.empty())
    throw std::invalid_argument("runShard: a shard, without joint elimination or a warm start");
  synth::checkRaceFits(task);
  const scene::Scene scene(task, termination.cancelFlag());
  const std::unique_ptr<synth::SearchStrategy> strategy = strategyOf(options);
  TaskSolver solver({task, scene, *strategy, options.synth, options.plan, options.refine, progress, termination});
  const std::vector<int> open = openTargets(task, provedUnreachable(task, scene));
  ShardReport report;
  if (!open.empty()) solver.solve(open, 0, true);  // as `run` does first (synthesizeAndPlan stops after the search)
  report.stopped = termination.stop();
  report.time_s = termination.elapsed();
  return report;
}

Report run(const task::TaskSpec& task, const Options& options, const run::ProgressFn& progress,
           const run::Termination& termination) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("pipeline options: " + why);
  synth::checkRaceFits(task);
  const scene::Scene scene(task, termination.cancelFlag());
  results::OutputFolder folder(options.out_dir);
  const std::unique_ptr<synth::SearchStrategy> strategy = strategyOf(options);
  TaskSolver solver({task, scene, *strategy, options.synth, options.plan, options.refine, progress, termination});

  // Targets a check proves out of reach take no search; Problem 1 on the rest, then what
  // the task asks for when that is not solved (docs/TASK_FORMAT.md, on_infeasible).
  const std::vector<UnreachedReason> proved = provedUnreachable(task, scene);
  const std::vector<int> open = openTargets(task, proved);
  std::vector<AssignedRun> runs;
  std::vector<results::EliminationStage> elimination;
  std::optional<results::WarmStartResult> warm;
  if (!open.empty()) {
    // A warm start tries the earlier arm, seeded, first; the search below runs only
    // when that does not solve.
    std::optional<AssignedRun> seeded;
    if (!options.warm_start.empty()) {
      const WarmStart ws = warmStart(task, options.warm_start);
      AssignedRun a = solver.solveFixed(ws.task, open, ws.seed);
      const bool used = a.solved() && a.run.summary.designs.front().from_seed;
      warm = results::WarmStartResult{options.warm_start, a.solved(),
                                      ws.detail + (a.solved() ? (used ? "; solved from the seed"
                                                                      : "; solved by another start on the same arm")
                                                              : "; it did not solve: searched from scratch")};
      if (a.solved()) seeded = std::move(a);
    }
    // Elimination starts from the most joints: dof.max (or the modules given). After a
    // warm start it runs too when the task allows fewer joints than the earlier arm's:
    // a moved target may let a smaller arm do it, as a search from below would find.
    const bool eliminate = options.eliminate || (seeded && task.robot.dof);
    AssignedRun first = seeded ? std::move(*seeded)
                        : eliminate && task.robot.dof ? solver.solve(open, task.robot.dof->max)
                                                      : solver.solve(open, 0, true);
    if (eliminate && !seeded && !first.solved() && task.robot.dof && task.robot.dof->max > task.robot.dof->min) {
      first = solver.solve(open, 0, true);  // the most joints do not solve: bounded synthesis from below
    } else if (eliminate && first.solved()) {
      first = eliminateJoints(solver, std::move(first),
                              {task.robot.dof ? task.robot.dof->min : 1, options.eliminate ? 0 : kWarmStartRounds},
                              elimination);
    }
    if (first.solved()) {
      runs.push_back(std::move(first));
    } else if (task.on_infeasible == task::OnInfeasible::Report) {
      // The best partial design: when the search's design misses targets, the targets
      // one design reaches are grown in task order (max-subtask without its exchanges).
      if (first.reached().size() < open.size() && !termination.stop())
        first = solver.maximize(open, std::move(first), false);
      runs.push_back(std::move(first));
    }
    else if (task.on_infeasible == task::OnInfeasible::MaxSubtask)
      runs.push_back(solver.maximize(open, std::move(first)));
    else
      runs = solver.cover(open, std::move(first));
  }
  if (progress) {
    run::Progress p;
    p.stage = "writing";
    p.elapsed = termination.elapsed();
    progress(p);
  }

  Report report;
  report.out_dir = options.out_dir;
  results::Result& r = report.result;
  r.task = task.name;
  r.on_infeasible = task::to_string(task.on_infeasible);
  const synth::SearchSummary& s = solver.totals();
  r.seeds_started = s.seeds_started;
  r.seeds_converged = s.seeds_converged;
  r.candidates_tried = s.candidates_tried;
  r.seeding_time_s = s.seeding_s;
  r.nlp_time_s = s.nlp_s;
  r.nlp_longest_time_s = s.nlp_longest_s;
  r.nlp_solves = s.nlp_solves;
  r.nlp_iterations = s.nlp_iterations;
  r.method = strategy->name();
  r.rng_seed = options.synth.rng_seed;
  r.threads = synth::resolveThreads(options.synth.threads);
  r.searches = solver.searches();
  r.elimination = elimination;
  r.warm_start = warm;

  for (const AssignedRun& a : runs) {
    for (std::size_t i = 0; i < a.run.task.targets.size(); ++i)
      if (a.run.original_target[i] < 0) r.via_points.push_back(a.run.task.targets[i].position);
    r.refinement.insert(r.refinement.end(), a.run.rounds.begin(), a.run.rounds.end());
    for (std::size_t i = 0; i < a.run.summary.designs.size(); ++i)
      r.designs.push_back(
          writeDesign(task, scene, a.run, i, static_cast<int>(r.designs.size()) + 1, options.extras,
                      termination.elapsed(), folder));
  }

  // The check reads back what was just written; only what holds there is reported.
  const FolderVerdict verdict = checkFolder(task, scene, folder.staging(), r);
  for (std::size_t i = 0; i < r.designs.size(); ++i) {
    results::DesignResult& e = r.designs[i];
    const DesignVerdict& v = verdict.designs[i];
    std::vector<results::TargetResult> verified;
    for (std::size_t t = 0; t < e.targets.size(); ++t) {
      if (!v.targets[t].reached) continue;
      results::TargetResult tr = e.targets[t];
      tr.position_error = v.targets[t].pose.position_error;
      tr.angle_error_deg = v.targets[t].pose.angle_error_deg;
      tr.min_clearance = v.targets[t].pose.min_clearance;
      tr.max_torque_ratio = v.targets[t].pose.max_torque_ratio;
      tr.tool_position = v.targets[t].pose.tool_position;
      tr.tool_axis = v.targets[t].pose.tool_axis;
      verified.push_back(tr);
    }
    e.targets = verified;
    for (const auto& l : v.loads) e.loads.push_back({l.module + 1, e.modules[l.module], l.carried, l.max_mass});
    e.trajectory_min_clearance = v.trajectory.min_clearance;
    e.motion.duration_s = v.trajectory.duration_s;
    e.motion.effort = v.trajectory.effort;
    e.motion.max_speed_ratio = v.trajectory.motion.max_speed_ratio;
    e.motion.max_acceleration_ratio = v.trajectory.motion.max_acceleration_ratio;
    e.motion.max_torque_ratio = v.trajectory.motion.max_torque_ratio;
    e.motion.max_torque_joint = v.trajectory.motion.max_torque_joint + 1;
    e.motion.max_torque_time_s = v.trajectory.motion.max_torque_time;
    e.motion.limits_ok = v.trajectory.has_motion && v.trajectory.motion.ok;
    e.tool_path_length = v.trajectory.tool_path_length;
    e.target_tour_length = v.trajectory.target_tour_length;
    e.path_length_ratio = e.target_tour_length > 1e-9 ? e.tool_path_length / e.target_tour_length : 0.0;
    e.trajectory_ok = v.trajectory.ok;
    e.trajectory_reason = v.trajectory.why;
  }

  // A reason for every target no verified design reaches.
  std::vector<int> reached;
  for (std::size_t t = 0; t < verdict.reached.size(); ++t)
    if (verdict.reached[t]) reached.push_back(static_cast<int>(t));
  for (std::size_t t = 0; t < verdict.reached.size(); ++t) {
    if (verdict.reached[t]) continue;
    r.unreached_targets.push_back(static_cast<int>(t));
    const auto p = std::find_if(proved.begin(), proved.end(), [&](const auto& u) { return u.target == int(t); });
    if (p != proved.end()) r.unreached.push_back(*p);
    else if (auto skipped = baseInObstacle(r.searches, static_cast<int>(t))) r.unreached.push_back(*skipped);
    else r.unreached.push_back(solver.diagnose(static_cast<int>(t), reached));
  }
  r.cover_complete = r.unreached_targets.empty() && !r.designs.empty();
  r.time_limited = termination.stoppedByDeadline();
  r.cancelled = termination.stoppedByCancel();
  // Design 1 reaches every target, verified, along a verified trajectory.
  const bool any_proved = std::any_of(r.unreached.begin(), r.unreached.end(), [](const auto& u) { return u.proved; });
  r.status = statusOf(verdict, runs.size() == 1, verdict.first_design_solves, any_proved,
                      r.time_limited || r.cancelled);
  r.time_s = termination.elapsed();
  folder.write(results::kResultJson, results::resultJson(r));
  folder.commit();
  return report;
}

}  // namespace modsynth::pipeline
