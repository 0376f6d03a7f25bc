#include "modsynth/pipeline/task_solver.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace modsynth::pipeline {

std::vector<int> AssignedRun::reached() const {
  std::vector<int> out;
  for (const auto& d : run.summary.designs)
    for (const int t : d.reached)
      if (run.original_target[t] >= 0) out.push_back(run.original_target[t]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool AssignedRun::solved() const {
  if (run.summary.status != synth::SearchStatus::Solved) return false;
  return std::all_of(run.trajectories.begin(), run.trajectories.end(), [](const auto& t) { return t.ok(); });
}

void TaskSolver::count(const synth::SearchSummary& s) {
  totals_.seeds_started += s.seeds_started;
  totals_.seeds_converged += s.seeds_converged;
  totals_.candidates_tried += s.candidates_tried;
  totals_.seeding_s += s.seeding_s;
  totals_.nlp_s += s.nlp_s;
  totals_.nlp_longest_s = std::max(totals_.nlp_longest_s, s.nlp_longest_s);
  totals_.nlp_solves += s.nlp_solves;
  totals_.nlp_iterations += s.nlp_iterations;
}

void TaskSolver::record(const std::vector<int>& targets, const synth::SearchSummary& s) {
  count(s);
  results::SearchResult r;
  r.targets = targets;
  r.outcome = synth::to_string(s.status);
  for (const auto& l : s.levels)
    r.levels.push_back({l.dof, l.candidates, l.skipped, l.starts, l.minima, l.seen_once, l.new_minimum_chance,
                        l.outcome, l.refused, l.search, l.screens, l.screened});
  for (const auto& k : s.skipped) r.skipped.push_back({k.modules, k.base_label, k.part, k.obstacle, k.shortfall});
  searches_.push_back(std::move(r));
}

AssignedRun TaskSolver::run(const task::TaskSpec& subtask_of_targets, const std::vector<int>& targets,
                            const synth::SynthOptions& options) {
  AssignedRun out;
  out.targets = targets;
  out.run = synthesizeAndPlan(subtask_of_targets, c_.scene, c_.strategy, options, c_.plan, c_.refine, c_.progress,
                              c_.termination);
  for (int& o : out.run.original_target)
    if (o >= 0) o = targets[o];  // subtask indices to task indices
  record(targets, out.run.summary);
  return out;
}

synth::SynthOptions TaskSolver::firstDesign() const {
  synth::SynthOptions options = c_.synth;
  options.keep = 1;
  options.rank_later = false;
  return options;
}

AssignedRun TaskSolver::solve(const std::vector<int>& targets, int min_dof, bool ranked) {
  task::TaskSpec t = subtask(c_.task, targets);
  if (t.robot.dof && min_dof > t.robot.dof->min) t.robot.dof->min = std::min(min_dof, t.robot.dof->max);
  return run(t, targets, ranked ? c_.synth : firstDesign());
}

AssignedRun TaskSolver::solveFixed(const task::TaskSpec& fixed_task, const std::vector<int>& targets,
                                   const synth::SeedStart& seed, std::optional<int> rounds) {
  synth::SynthOptions options = firstDesign();
  options.seed = seed;
  if (rounds) {  // given up after the seed and `rounds` rounds, whatever the evidence says
    options.give_up_min_starts = 1 + *rounds * options.seeds;
    options.give_up_chance = 1.0;
  }
  return run(subtask(fixed_task, targets), targets, options);
}

AssignedRun TaskSolver::maximize(const std::vector<int>& targets, std::optional<AssignedRun> first, bool exchange) {
  AssignedRun best = first ? std::move(*first) : solve(targets);
  if (best.solved() || c_.termination.stop()) return best;
  // A target no design reaches on its own is in no feasible set: without those, the
  // rest is often the answer in one search.
  std::vector<int> possible;
  for (const int t : targets)
    if (reachableAlone(t)) possible.push_back(t);
  if (possible.empty() || c_.termination.stop()) return best;
  std::optional<AssignedRun> without_lone;  // the search of `possible`, when made
  if (possible.size() < targets.size()) {
    without_lone = solve(possible);
    if (without_lone->solved()) return std::move(*without_lone);
  }
  // Else grow what the best partial design reaches, in task order, by searches alone;
  // plan only the set found.
  std::vector<int> feasible;
  for (const int t : best.reached())
    if (std::binary_search(possible.begin(), possible.end(), t)) feasible.push_back(t);
  if (feasible.empty()) feasible.push_back(possible.front());
  feasible = grow(std::move(feasible), possible);
  // A set no target joins may still be beaten: one of its targets can stand in the way
  // of several others (the best partial design chose it). A target left out is
  // exchanged for the one target of the set it conflicts with pair by pair, or, when it
  // conflicts with none alone (only with the set), for each target of the set in turn;
  // the set is grown again and kept when larger, while that helps. The pairs are the
  // ones the unreached reasons name, so they are searched once for both.
  for (bool larger = exchange; larger && !c_.termination.stop();) {
    larger = false;
    for (const int t : possible) {
      if (larger || c_.termination.stop()) break;
      if (std::binary_search(feasible.begin(), feasible.end(), t)) continue;
      std::vector<int> conflicts;
      for (const int u : feasible)
        if (conflicts.size() < 2 && !reachableTogether(t, u)) conflicts.push_back(u);
      if (conflicts.size() > 1) continue;  // no single exchange lets t in
      const std::vector<int> exchanged = conflicts.empty() ? feasible : conflicts;  // feasible may change
      for (const int u : exchanged) {
        std::vector<int> swapped = feasible;
        swapped.erase(std::find(swapped.begin(), swapped.end(), u));
        swapped.insert(std::upper_bound(swapped.begin(), swapped.end(), t), t);
        if (c_.termination.stop() || !reachable(subtask(c_.task, swapped), c_.scene)) continue;
        std::vector<int> grown = grow(std::move(swapped), possible);
        if (grown.size() > feasible.size()) {
          feasible = std::move(grown);
          larger = true;
          break;
        }
      }
    }
  }
  if (without_lone && feasible == possible) return best;  // searched already, and not solved
  AssignedRun run = solve(feasible);
  return run.solved() ? std::move(run) : std::move(best);
}

std::vector<int> TaskSolver::grow(std::vector<int> feasible, const std::vector<int>& possible) {
  for (const int t : possible) {
    if (std::binary_search(feasible.begin(), feasible.end(), t)) continue;
    if (c_.termination.stop()) break;
    std::vector<int> more = feasible;
    more.insert(std::upper_bound(more.begin(), more.end(), t), t);
    if (reachable(subtask(c_.task, more), c_.scene)) feasible = std::move(more);
  }
  return feasible;
}

std::vector<AssignedRun> TaskSolver::cover(const std::vector<int>& targets, std::optional<AssignedRun> first,
                                           int max_designs) {
  std::vector<AssignedRun> out;
  std::vector<int> left = targets;
  while (!left.empty() && static_cast<int>(out.size()) < max_designs && !c_.termination.stop()) {
    // No exchange here: the targets a set leaves out are the next design's, and their
    // pairs with the set, which fail across a wall, would be searched for nothing.
    AssignedRun run = maximize(left, out.empty() ? std::move(first) : std::nullopt, false);
    const std::vector<int> reached = run.solved() ? run.targets : std::vector<int>{};
    if (reached.empty()) {
      if (out.empty()) out.push_back(std::move(run));  // nothing solved: the best partial design
      break;
    }
    std::vector<int> rest;
    std::set_difference(left.begin(), left.end(), reached.begin(), reached.end(), std::back_inserter(rest));
    out.push_back(std::move(run));
    left = rest;
  }
  return out;
}

bool TaskSolver::reachable(const task::TaskSpec& task, const scene::Scene& scene) {
  const synth::SearchSummary s = synth::searchCandidates(task, scene, firstDesign(), c_.strategy, {}, c_.termination);
  count(s);
  return s.status == synth::SearchStatus::Solved;
}

bool TaskSolver::reachableAlone(int t) {
  const auto it = alone_.find(t);
  if (it != alone_.end()) return it->second;
  const bool reached = reachable(subtask(c_.task, {t}), c_.scene);
  if (!c_.termination.stop()) alone_[t] = reached;  // a stopped search proves nothing
  return reached;
}

bool TaskSolver::reachableTogether(int a, int b) {
  const std::pair<int, int> key(std::min(a, b), std::max(a, b));
  const auto it = pairs_.find(key);
  if (it != pairs_.end()) return it->second;
  const bool reached = reachable(subtask(c_.task, {key.first, key.second}), c_.scene);
  if (!c_.termination.stop()) pairs_[key] = reached;
  return reached;
}

UnreachedReason TaskSolver::diagnose(int target, const std::vector<int>& reached) {
  UnreachedReason r;
  r.target = target;
  const task::TaskSpec alone = subtask(c_.task, {target});
  if (c_.termination.stop()) {
    r.reason = "not-found";
    r.detail = "the run was stopped before it was found";
    return r;
  }
  if (!reachableAlone(target)) {
    // Leave out one constraint at a time: the first whose absence makes it reachable is
    // what stands in the way (found by search, not proved).
    const task::Target& t = alone.targets.front();
    if (t.tip_axis || t.rpy_deg) {
      task::TaskSpec relaxed = alone;
      relaxed.targets.front().tip_axis.reset();
      relaxed.targets.front().rpy_deg.reset();
      if (reachable(relaxed, c_.scene)) {
        r.reason = "orientation";
        r.detail = "its position is reached alone, not with its orientation";
        return r;
      }
    }
    if (!alone.obstacles.empty()) {
      task::TaskSpec relaxed = alone;
      relaxed.obstacles.clear();
      if (reachable(relaxed, scene::Scene(relaxed))) {
        r.reason = "obstacles";
        r.detail = "reached alone without the obstacles, not with them";
        return r;
      }
    }
    if (alone.gravity.norm() > 0.0) {
      task::TaskSpec relaxed = alone;
      relaxed.gravity.setZero();
      if (reachable(relaxed, c_.scene)) {
        r.reason = "torque";
        r.detail = "reached alone without gravity, never within the continuous torques";
        return r;
      }
    }
    r.reason = "not-found";
    r.detail = "not reached alone within the search budget";
    return r;
  }
  // Reached alone: name the targets it cannot be reached together with, pair by pair.
  constexpr std::size_t kMaxPairs = 8;
  for (std::size_t i = 0; i < reached.size() && i < kMaxPairs && !c_.termination.stop(); ++i)
    if (!reachableTogether(target, reached[i])) r.conflicts.push_back(reached[i]);
  r.reason = "conflict";
  if (!r.conflicts.empty())
    r.detail = fmt::format("reached alone, not together with target(s) {}", fmt::join(r.conflicts, ", "));
  else if (reached.empty())
    r.detail = "reached alone, not together with the other targets";
  else
    r.detail = fmt::format("reached alone and with each of the first {} reached targets, not with all of them",
                           std::min(reached.size(), kMaxPairs));
  return r;
}

}  // namespace modsynth::pipeline
