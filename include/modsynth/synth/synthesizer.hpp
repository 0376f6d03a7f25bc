#pragma once
// `modsynth synth`: bounded synthesis over candidates (fewest joints first), and for
// each candidate rounds of `seeds` starts: a least-squares seeding run per start (in
// parallel threads), then the NLP over design and all waypoints (Ipopt, serialized) on
// the seeds that reach every target, in seed order. Each start draws from its own
// random stream derived from (rng_seed, candidate, start index), and results are merged
// in start order, so the thread count never changes the answer.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/nlp_solver.hpp"
#include "modsynth/task/task_spec.hpp"

namespace modsynth::synth {

struct SynthOptions {
  int seeds = 8;              ///< starts per round
  double time_limit = 60.0;   ///< wall seconds for the whole run
  std::uint64_t rng_seed = 1;
  int threads = 0;            ///< 0: all cores
  int max_rounds = 64;        ///< rounds before a candidate is given up for the next one
  NlpOptions nlp;
  bool IsValid(std::string* why) const;
};

SynthOptions optionsFromTask(const task::TaskSpec& task);

enum class SynthStatus { Solved, Partial, Infeasible, Timeout };
const char* to_string(SynthStatus status);

struct Design {
  Candidate candidate;
  model::Chain chain;
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> waypoints;  ///< joint angles at every waypoint
  std::vector<int> target_waypoint;        ///< waypoint index of each target
  std::vector<int> reached;                ///< targets reached within tolerance
  NlpStatus nlp_status = NlpStatus::Failed;
  int ipopt_status = 0;
  bool optimized = false;  ///< the NLP converged; otherwise the seeded path is kept
};

struct SynthSummary {
  SynthStatus status = SynthStatus::Infeasible;
  std::vector<Design> designs;
  std::vector<int> unreached;
  int seeds_started = 0;
  int seeds_converged = 0;  ///< starts whose seeding run reached every target
  int candidates_tried = 0;
  double time_s = 0.0;
  double seeding_s = 0.0;  ///< wall time in the seeding rounds
  double nlp_s = 0.0;      ///< wall time in the NLP
};

class DesignProblem;
struct ProblemWorkspace;

/// The design at point x of `problem` (made for candidate `c` and its chain), with the
/// targets whose rows all hold at their waypoints.
Design makeDesign(const Candidate& c, const model::Chain& chain, const DesignProblem& problem, const Eigen::VectorXd& x,
                  ProblemWorkspace& ws);

/// Indices of the targets no design in `designs` reaches.
std::vector<int> unreachedTargets(const std::vector<Design>& designs, int targets);

struct Progress {
  int dof = 0;
  int candidate = 0;
  int candidates = 0;
  int seeds_started = 0;
  double best_cost = 0.0;
  double elapsed = 0.0;
  std::string stage;
};

using ProgressFn = std::function<void(const Progress&)>;

/// Runs the synthesis. `cancel` (may be null) stops it between rounds with the best so far.
SynthSummary synthesize(const task::TaskSpec& task, const SynthOptions& options, const ProgressFn& progress = {},
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace modsynth::synth
