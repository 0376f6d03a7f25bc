#pragma once
// Bounded synthesis (Campos et al.): candidates fewest joints first, each searched round
// by round with a strategy until one reaches every target. One loop for every strategy,
// so the same situations give the same statuses. Budgets count rounds (work); a
// Termination only stops the run early.
#include <cstdint>
#include <string>
#include <vector>

#include "modsynth/run/progress.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/design.hpp"
#include "modsynth/synth/nlp_solver.hpp"
#include "modsynth/synth/search_strategy.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::synth {

struct SynthOptions {
  int seeds = 8;              ///< starts per round (multi-start)
  std::uint64_t rng_seed = 1;
  int threads = 0;            ///< 0: all cores
  int max_rounds = 64;        ///< rounds before a candidate is given up for the next one
  NlpOptions nlp;
  bool IsValid(std::string* why) const;
};

/// The task's solver settings (seeds, rng_seed, threads).
SynthOptions optionsFromTask(const task::TaskSpec& task);

/// The thread count `requested` stands for (0: the machine's cores).
int resolveThreads(int requested);

enum class SearchStatus {
  Solved,      ///< a design reaches every target
  Partial,     ///< the best design reaches some targets; every budget was spent
  Infeasible,  ///< no start reached any target; every budget was spent
  Stopped,     ///< the Termination stopped the search before its budgets were spent
};
const char* to_string(SearchStatus status);

struct SearchSummary {
  SearchStatus status = SearchStatus::Infeasible;
  std::vector<Design> designs;  ///< the solved design, or the best partial one
  std::vector<int> unreached;
  int seeds_started = 0;
  int seeds_converged = 0;  ///< starts whose first stage reached every target
  int candidates_tried = 0;
  double time_s = 0.0;
  double seeding_s = 0.0;  ///< wall time in seeding
  double nlp_s = 0.0;      ///< wall time in the NLP
};

/// Searches the candidates of `task` with `strategy`.
SearchSummary searchCandidates(const task::TaskSpec& task, const scene::Scene& scene, const SynthOptions& options,
                               const SearchStrategy& strategy, const run::ProgressFn& progress,
                               const run::Termination& termination);

}  // namespace modsynth::synth
