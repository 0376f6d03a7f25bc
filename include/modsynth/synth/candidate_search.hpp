#pragma once
// Bounded synthesis (Campos et al.): candidates fewest joints first, searched round by
// round with a strategy until one reaches every target. The candidates with the same
// number of joints take their rounds in turn, and (keep 1) the worse half by best
// residual is left behind after rounds 4, 8, 16, ...: time goes to the candidates whose
// starts come closest. One loop for every strategy, so the same situations give the
// same statuses. Budgets count rounds (work); a Termination only stops the run early.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modsynth/run/progress.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/design.hpp"
#include "modsynth/synth/nlp_solver.hpp"
#include "modsynth/synth/round_store.hpp"
#include "modsynth/synth/search_strategy.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::synth {

/// A start given rather than drawn: joint elimination's merged arm, or a warm start from
/// an earlier result. On the candidate with these modules and this base placement,
/// round 0 is this start alone and the rounds after it are the unseeded search's rounds
/// 0, 1, ...: a seed that fails costs its own start and changes nothing else.
struct SeedStart {
  std::vector<std::string> modules;
  std::string base_label;
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> q;  ///< per target of the task searched
  /// Every waypoint of an earlier solution with the same targets (q[i] at waypoint i of
  /// the layout), moved with the targets; empty: straight between the targets.
  std::vector<Eigen::VectorXd> waypoints;
};

struct SynthOptions {
  int seeds = 8;              ///< starts per round (multi-start)
  std::uint64_t rng_seed = 1;
  int threads = 0;            ///< 0: all cores
  int max_rounds = 64;        ///< rounds before a candidate is given up for the next one
  /// A candidate (the last one too) is given up on evidence once it has had at least
  /// `give_up_min_starts` starts and the chance that one more start ends in a local
  /// minimum not seen yet (MinimaTally) is at most `give_up_chance`.
  double give_up_chance = 0.05;
  int give_up_min_starts = 48;
  NlpOptions nlp;
  std::optional<SeedStart> seed;
  /// When set, a design that reaches every target is taken only when accept(design)
  /// holds (the pipeline plans its trajectory there); a refused one is a minimum like
  /// any other and the search goes on. After `accept_attempts` designs judged, the first
  /// refused one is taken as it is.
  std::function<bool(const Design&)> accept;
  int accept_attempts = 3;
  /// Designs to return: 1, the first design taken; more, every candidate with the
  /// fewest joints searched (each until it gives a design taken, or is given up) and
  /// the best `keep` of their designs by objective, best first.
  int keep = 1;
  /// Search every candidate with the fewest joints and return all their designs, by
  /// objective: the caller ranks them (by effort, once planned) and keeps `keep`.
  bool rank_later = false;
  /// This process is one shard of the search (round_store.hpp): it plays its slice's
  /// contenders to their own end and records their rounds in `store`.
  std::optional<ShardSlice> shard;
  /// A shard's rounds go here; without `shard`, the first search run with it takes its
  /// rounds from here (the merge of the shards) and runs only the rounds it lacks.
  std::shared_ptr<RoundStore> store;
  /// Every candidate of the fewest joints is searched: several designs are wanted.
  bool everyCandidate() const { return keep > 1 || rank_later; }
  bool IsValid(std::string* why) const;
};

/// The task's solver settings (seeds, rng_seed, threads).
SynthOptions optionsFromTask(const task::TaskSpec& task);

/// The thread count `requested` stands for (0: the cores this process may run on, its
/// affinity mask: a Slurm allocation or `taskset` gives fewer than the machine has).
int resolveThreads(int requested);

enum class SearchStatus {
  Solved,      ///< a design reaches every target
  Partial,     ///< the best design reaches some targets; every budget was spent
  Infeasible,  ///< no start reached any target; every budget was spent
  Stopped,     ///< the Termination stopped the search before its budgets were spent
};
const char* to_string(SearchStatus status);

/// A candidate given up before any start: a part fixed to the world is in an obstacle.
struct SkippedCandidate {
  int dof = 0;
  std::vector<std::string> modules;
  std::string base_label;
  std::string part;        ///< e.g. "the housing of module 1 (X5-9)"
  int obstacle = 0;        ///< index into the task's obstacles
  double shortfall = 0.0;  ///< m nearer than allowed
};

/// How hard the candidates with one number of joints were searched.
struct LevelEffort {
  int dof = 0;
  int candidates = 0;       ///< searched (not skipped)
  int skipped = 0;
  int screens = 0;          ///< kinematic classes screened (kinematic_twins.hpp)
  int screened = 0;         ///< candidates not searched: their class's screen reached no design
  int starts = 0;
  int minima = 0;           ///< distinct local minima, summed over the candidates
  int seen_once = 0;
  int refused = 0;          ///< designs reaching every target that `accept` refused
  double new_minimum_chance = 1.0;  ///< the largest over the level's candidates
  std::string outcome;      ///< solved, given up on evidence, round budget spent, generations spent, stopped, skipped
  std::string search = "race";  ///< how its candidates were searched: race or genetic
};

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
  double nlp_longest_s = 0.0;  ///< wall time of the longest start's NLP
  int nlp_solves = 0, nlp_iterations = 0;  ///< Ipopt runs and their iterations
  std::vector<LevelEffort> levels;           ///< by DoF, fewest first
  std::vector<SkippedCandidate> skipped;
};

/// Searches the candidates of `task` with `strategy`.
SearchSummary searchCandidates(const task::TaskSpec& task, const scene::Scene& scene, const SynthOptions& options,
                               const SearchStrategy& strategy, const run::ProgressFn& progress,
                               const run::Termination& termination);

}  // namespace modsynth::synth
