#pragma once
// The baseline of Campos et al. Sec. IV-A, for comparison, as a strategy of the
// candidate loop: a genetic algorithm over the design vector, with an inverse-kinematics
// solve per task point (NLopt) inside the fitness
//   F = 1 / sum_i F_i,  F_i = |p_i - T_i| + (1e7 on collision, 1e-7 otherwise).
// The `elite` fittest form the next generation; children come by tournament selection,
// blend crossover and Gaussian mutation. A run (one round) stops when
// F > 1 / (n_task * 0.001) or after `generations`; a run whose best design fails the
// check (the same rows as the main method) is followed by a new run. Two extensions,
// so the baseline can face the same tasks: an angle error (in units of its tolerance,
// times the position tolerance) joins F_i for targets with a tip axis or orientation,
// and a torque over the continuous limit counts as a collision.
// Run r of candidate c draws from streamSeed(rng_seed, c, kGaStream + r).
#include "modsynth/synth/search_strategy.hpp"

namespace modsynth::synth {

struct GaOptions {
  int population = 40;          ///< designs per generation
  int elite = 20;               ///< the fittest kept (the paper's 20)
  int generations = 15;         ///< per run (the paper's 15)
  int ik_restarts = 2;          ///< random starts of each IK solve
  int ik_iterations = 200;      ///< NLopt evaluations per IK start
  double mutation = 0.1;        ///< Gaussian sigma, as a fraction of each variable's range
  int runs_per_candidate = 3;   ///< runs before the next candidate is tried
  bool IsValid(std::string* why) const;
};

class GeneticSearch : public SearchStrategy {
 public:
  explicit GeneticSearch(GaOptions options = {});
  std::string name() const override { return "ga"; }
  int roundsPerCandidate(const SynthOptions& options) const override;
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& context) const override;

 private:
  GaOptions ga_;
};

}  // namespace modsynth::synth
