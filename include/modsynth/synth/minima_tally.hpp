#pragma once
// How hard a candidate was searched: the local minima its starts ended in, told apart by
// their residual (kRelativeTolerance), and the Good-Turing estimate of the chance that one more
// start ends in a minimum not seen yet: the share of starts whose minimum was seen
// exactly once. A solution is a minimum too; when every basin not yet seen holds little
// probability, more starts are unlikely to find one.
#include <vector>

namespace modsynth::synth {

class MinimaTally {
 public:
  /// The residual of a start that did not reach every target.
  void add(double cost);
  int starts() const { return static_cast<int>(costs_.size()); }
  int minima() const;
  int seenOnce() const;
  /// seenOnce() / starts(); 1 before any start.
  double newMinimumChance() const;

  /// Residuals within this relative difference count as one minimum. Measured on the
  /// paper tasks and generated partially infeasible ones (docs/ARCHITECTURE.md): 1e-2
  /// kept failing levels going for 500-1500 starts (starts that end at their iteration
  /// limit scatter); 0.1 gives them up 2-3 times sooner and loses no paper task a joint.
  static constexpr double kRelativeTolerance = 0.1;

 private:
  std::vector<int> groupSizes() const;
  std::vector<double> costs_;  // kept sorted
};

}  // namespace modsynth::synth
