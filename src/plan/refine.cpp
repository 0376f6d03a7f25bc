#include "modsynth/plan/refine.hpp"

#include <chrono>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/synth/genetic_baseline.hpp"

namespace modsynth::plan {

PipelineResult synthesizeAndPlan(const task::TaskSpec& task, const synth::SynthOptions& synth_options,
                                 const PlanOptions& plan_options, const RefineOptions& refine,
                                 const synth::ProgressFn& progress, const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  PipelineResult out;
  out.task = task;
  for (std::size_t i = 0; i < task.targets.size(); ++i) out.original_target.push_back(static_cast<int>(i));
  task::TaskSpec previous_task;
  std::vector<int> previous_original;

  for (int round = 0;; ++round) {
    synth::SynthOptions so = synth_options;
    so.time_limit = std::max(0.1, synth_options.time_limit - elapsed());
    synth::SynthSummary summary = refine.genetic_baseline ? synth::synthesizeGa(out.task, so, {}, progress, cancel)
                                                          : synth::synthesize(out.task, so, progress, cancel);
    if (round > 0 && summary.status != synth::SynthStatus::Solved) {
      // The via points made the task harder than it was: keep the last design that
      // reached every target, with its (partly failed) trajectory.
      out.task = previous_task;
      out.original_target = previous_original;
      out.rounds.back().added.clear();
      out.rounds.back().note = "re-synthesis with via points failed: kept the design of round " +
                               std::to_string(round - 1);
      break;
    }
    out.summary = std::move(summary);
    out.trajectories.clear();
    if (!refine.plan || out.summary.status != synth::SynthStatus::Solved) break;
    for (const auto& d : out.summary.designs)
      out.trajectories.push_back(planTrajectory(out.task, d, plan_options, synth_options.time_limit - elapsed()));
    const PlannedTrajectory& traj = out.trajectories.front();
    RefinementRound rr;
    rr.round = round;
    for (const auto& s : traj.segments) rr.failed_segments += !s.ok();
    out.trajectory_ok = traj.ok();
    if (out.trajectory_ok || round >= refine.max_rounds || elapsed() >= synth_options.time_limit ||
        (cancel && cancel->load())) {
      out.rounds.push_back(rr);
      break;
    }
    // A via point for every failed segment, inserted between its two targets.
    const synth::Design& design = out.summary.designs.front();
    kinematics::ChainWorkspace ws(design.chain);
    std::vector<task::Target> targets;
    std::vector<int> original;
    for (std::size_t i = 0; i < out.task.targets.size(); ++i) {
      targets.push_back(out.task.targets[i]);
      original.push_back(out.original_target[i]);
      if (i + 1 == out.task.targets.size() || traj.segments[i].ok()) continue;
      const SegmentPlan& seg = traj.segments[i];
      Eigen::Vector3d via = 0.5 * (out.task.targets[i].position + out.task.targets[i + 1].position);
      if ((seg.closest - design.waypoints[design.target_waypoint[i]]).norm() > 1e-6) {
        kinematics::forwardKinematics(design.chain, ws, seg.closest, design.d);
        via = ws.p[design.chain.toolFrame()];
      }
      task::Target t;
      t.position = via;
      t.tolerance.position = refine.via_tolerance;
      targets.push_back(t);
      original.push_back(-1);
      rr.added.push_back(via);
    }
    out.rounds.push_back(rr);
    previous_task = out.task;
    previous_original = out.original_target;
    out.task.targets = targets;
    out.original_target = original;
  }
  out.summary.time_s = elapsed();
  return out;
}

}  // namespace modsynth::plan
