#pragma once
// How one candidate is searched, round by round. The candidate loop
// (candidate_search.hpp) owns the order of candidates, the budgets and the statuses;
// a strategy only says what one round of starts finds. The NLP multi-start and
// Campos et al.'s GA are two strategies; new ones plug in the same way.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/run/termination.hpp"
#include "modsynth/synth/design.hpp"

namespace modsynth::synth {

struct SynthOptions;

/// What a strategy may use to search one candidate; everything outlives the search.
struct CandidateContext {
  int index = 0;  ///< position in the candidate list: drives the random streams
  const Candidate& candidate;
  const model::Chain& chain;
  const constraints::WaypointModel& model;
  const DesignProblem& problem;
  const SynthOptions& options;
  int threads = 1;
  std::function<void(const char* stage)> report;  ///< progress (may be empty)
  /// A screen of a kinematic class (kinematic_twins.hpp): a round ends at its first start
  /// that reaches every target, counted in `converged`, with no NLP and no design.
  bool screen = false;
};

/// What one round found.
struct RoundOutcome {
  std::optional<Design> solved;   ///< reaches every target, every row holds at every waypoint
  std::optional<Design> partial;  ///< else the best design that reaches some target
  int starts = 0;                 ///< starts made this round
  int converged = 0;              ///< starts whose first stage reached every target
  double best_cost = 0.0;         ///< the lowest residual of the round
  /// The residual of each start that did not reach every target (the local minima it
  /// ended in); empty for strategies without starts of that kind (the GA).
  std::vector<double> minima;
  double seeding_s = 0.0, nlp_s = 0.0;  ///< wall time by stage (reported, never used)
  double nlp_longest_s = 0.0;  ///< wall time of its longest start's NLP (reported)
  int nlp_solves = 0, nlp_iterations = 0;  ///< Ipopt runs and their iterations (reported)
};

class CandidateSearch {
 public:
  virtual ~CandidateSearch() = default;
  /// Runs round `round` (0, 1, ...); stops early when `termination` says so. A round
  /// depends only on its number and the context, never on the rounds run before it: the
  /// search runs rounds in worker processes and shards, in any order, on copies.
  /// Scratch space may be kept between rounds; state that changes an answer may not.
  virtual RoundOutcome round(int round, const run::Termination& termination) = 0;
};

class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  virtual std::string name() const = 0;  ///< as result.json's `method`
  /// Rounds a candidate gets before the next one is tried (the last one keeps going
  /// until it is solved or the run is stopped).
  virtual int roundsPerCandidate(const SynthOptions& options) const = 0;
  virtual std::unique_ptr<CandidateSearch> begin(const CandidateContext& context) const = 0;
  /// Whether its searches honour CandidateContext::screen.
  virtual bool screens() const { return false; }
};

}  // namespace modsynth::synth
