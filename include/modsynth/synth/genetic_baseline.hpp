#pragma once
// The baseline of Campos et al. Sec. IV-A, for comparison: a genetic algorithm over the
// design vector, with an inverse-kinematics solve per task point (NLopt) inside the
// fitness
//   F = 1 / sum_i F_i,  F_i = |p_i - T_i| + (1e7 on collision, 1e-7 otherwise).
// The 20 fittest form the next generation; children come by tournament selection,
// blend crossover and Gaussian mutation. A run stops when F > 1 / (n_task * 0.001),
// after 15 generations, or at the time limit; a run whose best design fails the check
// (the same rows as the main method) is reseeded and run again. Two extensions, so the
// baseline can face the same tasks: an angle error (in units of its tolerance, times
// the position tolerance) joins F_i for targets with a tip axis or orientation, and a
// torque over the continuous limit counts as a collision.
#include "modsynth/synth/synthesizer.hpp"

namespace modsynth::synth {

struct GaOptions {
  int population = 40;       ///< designs per generation
  int elite = 20;            ///< the fittest kept (the paper's 20)
  int generations = 15;      ///< per run (the paper's 15)
  int ik_restarts = 2;       ///< random starts of each IK solve
  int ik_iterations = 200;   ///< NLopt evaluations per IK start
  double mutation = 0.1;     ///< Gaussian sigma, as a fraction of each variable's range
  bool IsValid(std::string* why) const;
};

/// Same contract as synthesize(): candidates fewest joints first, each given an equal
/// share of the time left; `options.rng_seed` seeds every run.
SynthSummary synthesizeGa(const task::TaskSpec& task, const SynthOptions& options, const GaOptions& ga = {},
                          const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace modsynth::synth
