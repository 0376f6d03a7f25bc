#pragma once
// Campos et al.'s three problems on a task's targets, each search a full
// synthesizeAndPlan (candidates fewest joints first, planning, refinement):
//   Problem 1  solve(T):     one design for the targets T;
//   Problem 2  maximize(T):  the largest subset of T one design reaches (the best partial
//                            design's targets, then every other target added in task
//                            order while one design still reaches them all; then a
//                            target left out exchanged for one of the set and the set
//                            grown again, while that gives a larger set), then the
//                            fewest joints for it;
//   Problem 3  cover(T):     designs for disjoint subsets until every target is reached
//                            (each a Problem 2 on what is left, without the exchange),
//                            at most `max_designs`.
// And why a target is not reached, found by searching it alone and with one constraint
// left out at a time. Every search shares the run's Termination.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "modsynth/pipeline/refinement.hpp"
#include "modsynth/pipeline/unreached_reason.hpp"
#include "modsynth/results/result_file.hpp"
#include "modsynth/synth/candidate_search.hpp"
#include "modsynth/synth/search_strategy.hpp"

namespace modsynth::pipeline {

/// One design of an answer: the targets it was searched for (task indices, in order)
/// and its run, whose original_target indexes the whole task.
struct AssignedRun {
  std::vector<int> targets;
  RefinedRun run;
  /// The targets the run's design reaches (task indices), by its rows.
  std::vector<int> reached() const;
  /// Every target reached and every segment connected.
  bool solved() const;
};

struct SolverContext {
  const task::TaskSpec& task;
  const scene::Scene& scene;
  const synth::SearchStrategy& strategy;
  const synth::SynthOptions& synth;
  const plan::PlanOptions& plan;
  const RefinementOptions& refine;
  const run::ProgressFn& progress;
  const run::Termination& termination;
};

class TaskSolver {
 public:
  explicit TaskSolver(SolverContext context) : c_(context) {}

  /// Problem 1 on `targets`, with at least `min_dof` joints when the robot is searched.
  /// `ranked`: the task's ranking (SynthOptions keep and rank_later); every other search
  /// takes its first design.
  AssignedRun solve(const std::vector<int>& targets, int min_dof = 0, bool ranked = false);
  /// Problem 1 on `targets` for the one arm of `fixed_task` (same targets as the task),
  /// with `seed` as its first start.
  /// With `rounds`: the arm gets its seed and that many rounds of starts (0: the seed
  /// alone), not a full search.
  AssignedRun solveFixed(const task::TaskSpec& fixed_task, const std::vector<int>& targets, const synth::SeedStart& seed,
                         std::optional<int> rounds = std::nullopt);
  /// Problem 2 on `targets`; `first` is a run of Problem 1 on the same targets, if one
  /// was made; `exchange`: improve the grown set by exchanging targets (see above).
  AssignedRun maximize(const std::vector<int>& targets, std::optional<AssignedRun> first = std::nullopt,
                       bool exchange = true);
  /// Problem 3 on `targets`.
  std::vector<AssignedRun> cover(const std::vector<int>& targets, std::optional<AssignedRun> first = std::nullopt,
                                 int max_designs = 4);
  /// Why `target` is not reached; `reached` are targets a design does reach (to name
  /// the ones it conflicts with).
  UnreachedReason diagnose(int target, const std::vector<int>& reached);

  /// Every search made so far, for result.json, and their work in all.
  const std::vector<results::SearchResult>& searches() const { return searches_; }
  const synth::SearchSummary& totals() const { return totals_; }
  const SolverContext& context() const { return c_; }

 private:
  // The task's search options taking the first design found (no ranking).
  synth::SynthOptions firstDesign() const;
  // synthesizeAndPlan on `subtask_of_targets` (the task cut to `targets`), its target
  // indices mapped back to the task's, and the search recorded.
  AssignedRun run(const task::TaskSpec& subtask_of_targets, const std::vector<int>& targets,
                  const synth::SynthOptions& options);
  // Whether a search of `task` (no planning) finds a design reaching all its targets.
  bool reachable(const task::TaskSpec& task, const scene::Scene& scene);
  // Whether target t is reachable on its own (searched once, then remembered).
  bool reachableAlone(int t);
  // Whether targets a and b are reachable together (searched once, then remembered).
  bool reachableTogether(int a, int b);
  // `feasible` with every target of `possible` added, in order, that a design still
  // reaches together with the set (both sorted).
  std::vector<int> grow(std::vector<int> feasible, const std::vector<int>& possible);
  void record(const std::vector<int>& targets, const synth::SearchSummary& s);  // and count it
  void count(const synth::SearchSummary& s);

  SolverContext c_;
  std::vector<results::SearchResult> searches_;
  synth::SearchSummary totals_;  // seeds, candidates and stage times of every search
  std::map<int, bool> alone_;
  std::map<std::pair<int, int>, bool> pairs_;
};

}  // namespace modsynth::pipeline
