#pragma once
// The main strategy: rounds of `seeds` starts per candidate. Each start is a
// Levenberg-Marquardt run over the design and the target configurations (TargetSeeder,
// milliseconds, in parallel threads); the first start of the round, in start order,
// that reaches every target seeds the NLP over design and all waypoints (Ipopt, on the
// calling thread), which adds the path, joint-motion, torque and length objectives.
// Start s of round r draws from streamSeed(rng_seed, candidate, r * seeds + s) and
// results are merged in start order, so the thread count never changes the answer.
#include "modsynth/synth/search_strategy.hpp"
#include "modsynth/synth/target_seeder.hpp"

namespace modsynth::synth {

class MultistartSearch : public SearchStrategy {
 public:
  explicit MultistartSearch(SeedOptions seeding = {}) : seeding_(seeding) {}
  std::string name() const override { return "nlp"; }
  int roundsPerCandidate(const SynthOptions& options) const override;
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& context) const override;
  bool screens() const override { return true; }

 private:
  SeedOptions seeding_;
};

}  // namespace modsynth::synth
