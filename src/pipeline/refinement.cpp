#include "modsynth/pipeline/refinement.hpp"

#include <algorithm>
#include <climits>
#include <limits>

#include <fmt/format.h>

#include "modsynth/kinematics/chain_dynamics.hpp"
#include "modsynth/math/random_streams.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::pipeline {
namespace {

// The midpoint of the two targets of a failed segment, moved out of any obstacle (and its
// clearance band) along the distance gradient. A point the failed design cannot reach is
// the point: on the design's own reachable surface (the planner's closest state, say),
// the re-synthesis would find the same split workspace again.
Eigen::Vector3d viaPoint(const task::Target& a, const task::Target& b, const scene::Scene& scene, double clear) {
  Eigen::Vector3d p = 0.5 * (a.position + b.position);
  for (int step = 0; step < 20; ++step) {
    bool moved = false;
    for (const auto& shape : scene.shapes()) {
      const geometry::SegmentDistance d = scene::segmentDistance(p, p, shape);
      const Eigen::Vector3d g = d.d_a + d.d_b;
      if (d.distance >= clear || g.norm() < 1e-12) continue;
      p += (clear - d.distance) * g.normalized();
      moved = true;
    }
    if (!moved) break;
  }
  return p;
}

// A design planned inside the search (SynthOptions::accept) and its trajectory.
struct PlannedDesign {
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> waypoints;
  plan::PlannedTrajectory trajectory;
};

// Whether two designs are one local minimum: the same parameters and joint path within
// `tol` (the planner would find what it found before).
bool sameMinimum(const PlannedDesign& p, const synth::Design& design, double tol) {
  if (p.d.size() != design.d.size() || p.waypoints.size() != design.waypoints.size()) return false;
  if (p.d.size() > 0 && (p.d - design.d).cwiseAbs().maxCoeff() > tol) return false;
  for (std::size_t k = 0; k < p.waypoints.size(); ++k)
    if ((p.waypoints[k] - design.waypoints[k]).cwiseAbs().maxCoeff() > tol) return false;
  return true;
}

// Romiti et al.'s ranking: the designs by the effort of the motion that would be written
// (writtenMotion); a design whose trajectory did not plan ranks last. The best `keep`
// stay.
void rankByEffort(RefinedRun& run, int keep) {
  const auto& designs = run.summary.designs;
  std::vector<double> effort;
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const bool planned = k < run.trajectories.size();
    if (planned && !run.trajectories[k].ok()) {
      effort.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    const plan::TimedPath timed = writtenMotion(designs[k], planned ? &run.trajectories[k] : nullptr, run.task);
    const kinematics::ChainDynamics dynamics(designs[k].chain, designs[k].d, run.task.gravity);
    // A motion that breaks a torque limit ranks after every one that holds them.
    effort.push_back(timed.torque_infeasible.empty()
                         ? kinematics::motionEffort(dynamics, timed.t, timed.q, timed.qd, timed.qdd)
                         : std::numeric_limits<double>::infinity());
  }
  std::vector<std::size_t> order(designs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return effort[a] < effort[b]; });
  order.resize(std::min(order.size(), static_cast<std::size_t>(keep)));
  std::vector<synth::Design> ranked;
  std::vector<plan::PlannedTrajectory> trajectories;
  for (const std::size_t k : order) {
    ranked.push_back(std::move(run.summary.designs[k]));
    if (k < run.trajectories.size()) trajectories.push_back(std::move(run.trajectories[k]));
  }
  run.summary.designs = std::move(ranked);
  run.trajectories = std::move(trajectories);
}

}  // namespace

const std::vector<Eigen::VectorXd>& writtenPath(const synth::Design& design, const plan::PlannedTrajectory* trajectory) {
  return trajectory ? trajectory->states : design.waypoints;
}

plan::TimedPath writtenMotion(const synth::Design& design, const plan::PlannedTrajectory* trajectory,
                              const task::TaskSpec& task) {
  const plan::JointLimits limits =
      plan::jointLimits(design.chain, task.planning.torque_limit == task::TorqueLimit::Peak);
  plan::TorqueModel torque;
  if (!design.chain.bodies.empty()) {
    const auto dynamics = std::make_shared<kinematics::ChainDynamics>(design.chain, design.d, task.gravity);
    torque = [dynamics](const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) {
      return dynamics->torques(q, dq, ddq);
    };
  }
  try {
    return plan::timePath(writtenPath(design, trajectory), limits, torque);
  } catch (const plan::MotionTooLong& e) {
    // The slowest joint's limits are what made the motion this long: name them.
    Eigen::Index j = 0;
    limits.speed.minCoeff(&j);
    throw task::InputError(fmt::format(
        "{}: a design's motion would last {:.3g} s in {:.3g} rows (at most {}): its slowest joint, {} ({}), has "
        "max_speed {:g} rad/s and max_acceleration {:g} rad/s^2; raise them in the catalog or give fewer targets",
        task.file.empty() ? std::string("task") : task.file, e.seconds, e.rows, task::Limits::motion_rows,
        design.chain.joints[j].name, design.chain.joints[j].module_name, limits.speed[j], limits.acceleration[j]));
  }
}

plan::WaypointPath waypointPath(const synth::Design& design, const std::vector<task::CobraTask::Return>& returns) {
  plan::WaypointPath path{&design.chain, design.d, design.waypoints, design.target_waypoint};
  for (const auto& r : returns) {
    const int at = path.target_waypoint.at(r.target), from = r.target > 0 ? path.target_waypoint[r.target - 1] : at;
    path.waypoints[at] = path.waypoints[path.target_waypoint.at(r.to)];
    for (int w = from + 1; w < at; ++w)
      path.waypoints[w] = path.waypoints[from] + double(w - from) / (at - from) * (path.waypoints[at] - path.waypoints[from]);
  }
  return path;
}

namespace {

// The task's returns among the planned task's targets (via points moved them).
std::vector<task::CobraTask::Return> plannedReturns(const task::TaskSpec& task, const std::vector<int>& original) {
  std::vector<task::CobraTask::Return> out;
  if (!task.cobra) return out;
  auto planned = [&](int t) { return static_cast<int>(std::find(original.begin(), original.end(), t) - original.begin()); };
  for (const auto& r : task.cobra->returns) out.push_back({planned(r.target), planned(r.to)});
  return out;
}

}  // namespace

RefinedRun synthesizeAndPlan(const task::TaskSpec& task, const scene::Scene& scene,
                             const synth::SearchStrategy& strategy, const synth::SynthOptions& synth_options,
                             const plan::PlanOptions& plan_options, const RefinementOptions& refine,
                             const run::ProgressFn& progress, const run::Termination& termination) {
  const double t0 = termination.elapsed();
  RefinedRun out;
  out.task = task;
  for (std::size_t i = 0; i < task.targets.size(); ++i) out.original_target.push_back(static_cast<int>(i));
  task::TaskSpec previous_task;
  std::vector<int> previous_original;
  std::vector<synth::LevelEffort> searched_below;  // levels a later round does not search again

  for (int round = 0;; ++round) {
    const std::uint64_t stream = math::kPlanStream + std::uint64_t(round) * 1024u;
    const auto returns = plannedReturns(task, out.original_target);
    auto plan = [&](const synth::Design& design, std::uint64_t k, bool probe = false) {
      return plan::planTrajectory(out.task, scene, waypointPath(design, returns), plan_options, termination,
                                  synth_options.rng_seed, stream + k, probe);
    };
    // The search takes a design only when its trajectory can be planned (up to
    // accept_attempts designs): another local minimum often passes where the first is
    // walled in, and costs less than a re-synthesis with via points.
    std::vector<PlannedDesign> planned;
    synth::SynthOptions options = synth_options;
    if (refine.plan)
      options.accept = [&](const synth::Design& design) {
        for (const auto& p : planned)
          if (sameMinimum(p, design, 1e-3)) return false;
        if (progress) {
          run::Progress p;
          p.stage = "planning";
          p.elapsed = termination.elapsed();
          progress(p);
        }
        // A probe: planning stops at the first failed segment. A refused design that is
        // kept after all is planned whole below (as design 0 on the probe's streams, so
        // the segments the probe planned come out the same).
        planned.push_back({design.d, design.waypoints, plan(design, 0, true)});
        const auto& t = planned.back().trajectory;
        return t.ok() || termination.stop();  // a segment cap that ran out is a failure, a stop is not
      };
    synth::SearchSummary summary = synth::searchCandidates(out.task, scene, options, strategy, progress, termination);
    if (options.shard) {  // a shard's search only records its rounds: the merge plans
      out.summary = std::move(summary);
      return out;
    }
    if (round > 0 && summary.status != synth::SearchStatus::Solved) {
      // The via points made the task harder than it was: keep the last design that
      // reached every target, with its (partly failed) trajectory.
      out.task = previous_task;
      out.original_target = previous_original;
      out.rounds.back().added_via_points.clear();
      out.rounds.back().note = "re-synthesis with via points failed: kept the design of round " +
                               std::to_string(round - 1);
      break;
    }
    out.summary = std::move(summary);
    out.trajectories.clear();
    const bool solved = out.summary.status == synth::SearchStatus::Solved;
    for (std::size_t k = 0; refine.plan && solved && k < out.summary.designs.size(); ++k) {
      const synth::Design& design = out.summary.designs[k];
      const auto it = std::find_if(planned.begin(), planned.end(), [&](const auto& p) { return sameMinimum(p, design, 0.0); });
      const bool whole = it != planned.end() && it->trajectory.ok();
      out.trajectories.push_back(whole ? it->trajectory : plan(design, k));
    }
    if (solved && synth_options.rank_later) rankByEffort(out, synth_options.keep);
    if (!refine.plan || !solved) break;
    const plan::PlannedTrajectory& traj = out.trajectories.front();
    results::RefinementResult rr;
    rr.round = round;
    for (const auto& s : traj.segments) rr.failed_segments += !s.ok();
    if (traj.ok() || round >= refine.max_rounds || traj.stopped() || termination.stop()) {
      out.rounds.push_back(rr);
      break;
    }
    // A via point for every failed segment, inserted between its two targets.
    std::vector<task::Target> targets;
    std::vector<int> original;
    for (std::size_t i = 0; i < out.task.targets.size(); ++i) {
      targets.push_back(out.task.targets[i]);
      original.push_back(out.original_target[i]);
      if (i + 1 == out.task.targets.size() || traj.segments[i].ok()) continue;
      const Eigen::Vector3d via = viaPoint(out.task.targets[i], out.task.targets[i + 1], scene,
                                           task.clearance + refine.via_tolerance);
      task::Target t;
      t.position = via;
      t.tolerance.position = refine.via_tolerance;
      targets.push_back(t);
      original.push_back(-1);
      rr.added_via_points.push_back(via);
    }
    out.rounds.push_back(rr);
    previous_task = out.task;
    previous_original = out.original_target;
    out.task.targets = targets;
    out.original_target = original;
    // More targets are no easier: the levels below this design's joints found nothing
    // for fewer targets, so the next round starts at its joints (their effort is kept).
    if (out.task.robot.dof) {
      const int dof = out.summary.designs.front().candidate.dof;
      for (const auto& level : out.summary.levels)
        if (level.dof < dof && level.dof >= out.task.robot.dof->min) searched_below.push_back(level);
      out.task.robot.dof->min = std::max(out.task.robot.dof->min, dof);
    }
  }
  // The kept search's levels, after those an earlier round searched below them (and
  // their starts and candidates in its counts, which stay the levels' sums).
  auto& levels = out.summary.levels;
  const int first = levels.empty() ? INT_MAX : levels.front().dof;
  std::vector<synth::LevelEffort> below;
  for (const auto& level : searched_below) {
    if (level.dof >= first) continue;
    below.push_back(level);
    out.summary.seeds_started += level.starts;
    out.summary.candidates_tried += level.candidates + level.skipped;
  }
  levels.insert(levels.begin(), below.begin(), below.end());
  out.summary.time_s = termination.elapsed() - t0;
  return out;
}

}  // namespace modsynth::pipeline
