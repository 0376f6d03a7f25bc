#pragma once
// The candidates of one DoF level as genomes of sub-assemblies, for the genetic search
// over module compositions (Romiti et al., Külz & Althoff) on levels too large to
// enumerate. Sub-assembly i is actuator i and what joins it to actuator i + 1 (the link
// or a bracket the alphabet names); the last gene is the base placement. A module set's
// genome joins every actuator to what follows (a bracket or none) and picks a tool. A genome
// becomes a Candidate only when the search draws it; one that breaks the stock, the
// strongest-first order, a mounting or a load limit is none.
#include <optional>
#include <random>
#include <vector>

#include "modsynth/model/reach_bound.hpp"
#include "modsynth/synth/candidates.hpp"

namespace modsynth::synth {

struct AssemblyGenome {
  std::vector<int> actuators;  ///< index into the level's actuators, base to tip
  std::vector<int> joins;      ///< joins[i] joins actuator i to i + 1: index into the joiners
  int placement = 0;           ///< base placement (placementCount order)
  int tool = 0;                ///< a module set's tool (ModuleChoices::tools)
  bool operator<(const AssemblyGenome& o) const {
    if (actuators != o.actuators) return actuators < o.actuators;
    if (joins != o.joins) return joins < o.joins;
    return placement != o.placement ? placement < o.placement : tool < o.tool;
  }
};

class AssemblySpace {
 public:
  /// `task` must outlive the space; `dof` >= 1, and the catalog has actuators.
  AssemblySpace(const task::TaskSpec& task, int dof);

  /// The candidate a genome stands for, or nullopt.
  std::optional<Candidate> candidate(const AssemblyGenome& g) const;
  /// Every gene drawn uniformly (it may stand for no candidate).
  AssemblyGenome random(std::mt19937_64& rng) const;
  /// Sub-assemblies 0 .. i-1 from `a`, the rest from `b`, i drawn in 1 .. dof-1; the
  /// placement from either.
  AssemblyGenome crossover(const AssemblyGenome& a, const AssemblyGenome& b, std::mt19937_64& rng) const;
  /// Each gene redrawn with chance 1 / (number of genes).
  void mutate(AssemblyGenome& g, std::mt19937_64& rng) const;
  /// A reach bound that holds for every candidate of the level: the base points of
  /// every placement, and the strongest-reaching actuator at every joint and joiner at
  /// every join (and after the last actuator) with the end effector.
  model::ReachBound reachBound() const;

 private:
  int draw(std::mt19937_64& rng, int n) const;
  const task::TaskSpec& task_;
  int dof_;
  ModuleChoices choices_;
  // The link first, then the brackets; a module set's: none (null), then its brackets.
  std::vector<const model::ModuleSpec*> joiners_;
  int slots_;  // actuators per genome: dof, or a module set's dof / joints per actuator
  int placements_;
};

}  // namespace modsynth::synth
