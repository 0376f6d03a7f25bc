// Rounds that travel between processes: a round encoded and decoded is the same round;
// a search's rounds in worker processes (--threads), and the merge of its shards' rounds
// (round_store.hpp), give the one-process search's designs and counts exactly.
#include "modsynth/synth/round_record.hpp"

#include <unistd.h>

#include <memory>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/synth/candidate_search.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/genetic_search.hpp"
#include "modsynth/synth/multistart_search.hpp"
#include "modsynth/synth/round_store.hpp"
#include "modsynth/task/task_reader.hpp"
#include "twelve_candidates.hpp"

namespace modsynth::synth {
namespace {

void expectSameDesign(const std::optional<Design>& a, const std::optional<Design>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->candidate.modules, b->candidate.modules);
  EXPECT_EQ(a->candidate.base_label, b->candidate.base_label);
  EXPECT_EQ(a->d, b->d);
  ASSERT_EQ(a->waypoints.size(), b->waypoints.size());
  for (std::size_t k = 0; k < a->waypoints.size(); ++k) EXPECT_EQ(a->waypoints[k], b->waypoints[k]);
  EXPECT_EQ(a->reached, b->reached);
  EXPECT_EQ(a->objective, b->objective);  // bit for bit: the same computation on the same numbers
  EXPECT_EQ(a->cost, b->cost);
  EXPECT_EQ(a->nlp_status, b->nlp_status);
  EXPECT_EQ(a->ipopt_status, b->ipopt_status);
  EXPECT_EQ(a->optimized, b->optimized);
  EXPECT_EQ(a->from_seed, b->from_seed);
  EXPECT_EQ(a->path_holds, b->path_holds);
}

struct OneCandidate {
  task::TaskSpec task = task::readTaskText(kTwelveCandidates, "t.yaml");
  scene::Scene scene{task};
  std::vector<Candidate> candidates = enumerateCandidates(task);
  model::Chain chain = model::buildChain(task.catalog, candidates.front().modules, candidates.front().chain_options);
  constraints::WaypointModel model{chain, task, scene};
  DesignProblem problem{model};
  SynthOptions options = optionsFromTask(task);
};

TEST(RoundRecord, ARoundDecodedIsTheRoundEncoded) {
  OneCandidate c;
  MultistartSearch strategy;
  auto search = strategy.begin({0, c.candidates.front(), c.chain, c.model, c.problem, c.options, 1, {}, false});
  bool solved = false, partial = false;
  for (int round = 0; round < 4; ++round) {
    const RoundOutcome out = search->round(round, run::Termination());
    const std::string bytes = encodeRound(out);
    const RoundOutcome back = decodeRound(bytes, c.candidates.front(), c.chain, c.problem);
    expectSameDesign(out.solved, back.solved);
    expectSameDesign(out.partial, back.partial);
    EXPECT_EQ(out.starts, back.starts);
    EXPECT_EQ(out.converged, back.converged);
    EXPECT_EQ(out.best_cost, back.best_cost);
    EXPECT_EQ(out.minima, back.minima);
    EXPECT_EQ(out.nlp_solves, back.nlp_solves);
    EXPECT_EQ(out.nlp_iterations, back.nlp_iterations);
    EXPECT_EQ(encodeRound(back), bytes);
    solved |= out.solved.has_value(), partial |= out.partial.has_value();
    // Cut short, or given to a candidate of another size: refused, never misread.
    EXPECT_THROW(decodeRound(std::string_view(bytes).substr(0, bytes.size() - 1), c.candidates.front(), c.chain,
                             c.problem),
                 std::runtime_error);
  }
  EXPECT_TRUE(solved || partial);  // the rounds above carried a design
  EXPECT_THROW(decodeRound("not a round", c.candidates.front(), c.chain, c.problem), std::runtime_error);
}

TEST(RoundStore, AStoreEncodedIsTheStoreDecoded) {
  RoundStore a;
  a.put({3, 0, 1}, std::string("one\0two", 7));
  a.put({3, 1, 0}, "screen");
  const RoundStore b = RoundStore::decode(a.encode(), "rounds.bin");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(*b.find({3, 0, 1}), std::string("one\0two", 7));
  EXPECT_EQ(*b.find({3, 1, 0}), "screen");
  EXPECT_EQ(b.find({3, 0, 0}), nullptr);
  RoundStore other;
  other.put({3, 0, 1}, "otherwise");
  EXPECT_FALSE(RoundStore(b).add(other));  // one round, two answers: not one search's
  const std::string bytes = a.encode();
  EXPECT_THROW(RoundStore::decode(bytes.substr(0, bytes.size() - 2), "rounds.bin"), std::runtime_error);
  EXPECT_THROW(RoundStore::decode(bytes + "x", "rounds.bin"), std::runtime_error);
}

void expectSameSearch(const SearchSummary& a, const SearchSummary& b) {
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.designs.size(), b.designs.size());
  for (std::size_t i = 0; i < a.designs.size(); ++i) expectSameDesign(a.designs[i], b.designs[i]);
  EXPECT_EQ(a.seeds_started, b.seeds_started);
  EXPECT_EQ(a.seeds_converged, b.seeds_converged);
  EXPECT_EQ(a.candidates_tried, b.candidates_tried);
  EXPECT_EQ(a.nlp_solves, b.nlp_solves);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (std::size_t i = 0; i < a.levels.size(); ++i) {
    EXPECT_EQ(a.levels[i].candidates, b.levels[i].candidates);
    EXPECT_EQ(a.levels[i].starts, b.levels[i].starts);
    EXPECT_EQ(a.levels[i].minima, b.levels[i].minima);
    EXPECT_EQ(a.levels[i].outcome, b.levels[i].outcome);
  }
}

// The twelve candidates, every one searched (keep 3), by either strategy.
class SpreadSearch : public ::testing::TestWithParam<bool> {
 protected:
  std::unique_ptr<SearchStrategy> strategy() const {
    if (!GetParam()) return std::make_unique<MultistartSearch>();
    GaOptions ga;
    ga.runs_per_candidate = 2, ga.generations = 4, ga.population = 10, ga.elite = 5;
    return std::make_unique<GeneticSearch>(ga);
  }
  SearchSummary search(const SynthOptions& options) const {
    return searchCandidates(task, scene, options, *strategy(), {}, run::Termination());
  }
  task::TaskSpec task = task::readTaskText(kTwelveCandidates, "t.yaml");
  scene::Scene scene{task};
};

TEST_P(SpreadSearch, WorkerProcessesGiveTheOneProcessAnswer) {
  SynthOptions options = optionsFromTask(task);
  options.keep = 3;
  options.threads = 1;
  const SearchSummary one = search(options);
  options.threads = 3;  // more workers than cores: the answer does not care
  expectSameSearch(one, search(options));
}

TEST_P(SpreadSearch, TheMergeOfItsShardsIsTheWholeSearch) {
  SynthOptions options = optionsFromTask(task);
  options.keep = 3;
  options.threads = 1;
  const SearchSummary whole = search(options);
  for (const int n : {1, 2, 5}) {
    auto merged = std::make_shared<RoundStore>();
    std::size_t recorded = 0;
    for (int i = n - 1; i >= 0; --i) {
      SynthOptions shard = options;
      shard.shard = ShardSlice{i, n};
      shard.store = std::make_shared<RoundStore>();
      search(shard);
      recorded += shard.store->size();
      ASSERT_TRUE(merged->add(*shard.store));
    }
    EXPECT_EQ(merged->size(), recorded);  // the slices do not overlap
    SynthOptions merge = options;
    merge.store = merged;
    const SearchSummary replayed = search(merge);
    expectSameSearch(whole, replayed);
    EXPECT_FALSE(merged->claim());  // the merge's search took the rounds
  }
}

// Multistart whose worker processes die on every third candidate's rounds.
class DyingWorkers : public SearchStrategy {
 public:
  std::string name() const override { return "nlp"; }
  int roundsPerCandidate(const SynthOptions& o) const override { return inner_.roundsPerCandidate(o); }
  bool screens() const override { return inner_.screens(); }
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& c) const override {
    struct Dying : CandidateSearch {
      Dying(std::unique_ptr<CandidateSearch> s, bool die, pid_t parent_pid) : inner(std::move(s)), dies(die), parent(parent_pid) {}
      RoundOutcome round(int r, const run::Termination& t) override {
        if (dies && getpid() != parent) _exit(3);
        return inner->round(r, t);
      }
      std::unique_ptr<CandidateSearch> inner;
      bool dies;
      pid_t parent;
    };
    return std::make_unique<Dying>(inner_.begin(c), c.index % 3 == 0, parent_);
  }

 private:
  MultistartSearch inner_;
  pid_t parent_ = getpid();
};

TEST(SpreadSearchWorkers, AWorkerThatDiesCostsTimeNotTheAnswer) {
  const task::TaskSpec task = task::readTaskText(kTwelveCandidates, "t.yaml");
  const scene::Scene scene(task);
  SynthOptions options = optionsFromTask(task);
  options.keep = 3;
  options.threads = 1;
  const SearchSummary one = searchCandidates(task, scene, options, MultistartSearch(), {}, run::Termination());
  options.threads = 2;
  expectSameSearch(one, searchCandidates(task, scene, options, DyingWorkers(), {}, run::Termination()));
}

// A level the genetic search over sub-assemblies takes: its workers are forked at each
// generation; its shards leave it to shard 0.
TEST(SpreadSearchWorkers, TheGeneticSearchOfALevelGivesOneAnswer) {
  task::TaskSpec task = task::readTaskText(kTwelveCandidates, "t.yaml");
  task.solver.search = task::SolverSettings::Search::Genetic;
  const scene::Scene scene(task);
  SynthOptions options = optionsFromTask(task);
  options.keep = 2;
  options.threads = 1;
  auto run = [&](const SynthOptions& o) { return searchCandidates(task, scene, o, MultistartSearch(), {}, run::Termination()); };
  const SearchSummary one = run(options);
  ASSERT_EQ(one.levels.at(0).search, "genetic");
  SynthOptions two = options;
  two.threads = 2;
  expectSameSearch(one, run(two));
  auto merged = std::make_shared<RoundStore>();
  for (int i = 0; i < 2; ++i) {
    SynthOptions shard = options;
    shard.shard = ShardSlice{i, 2};
    shard.store = std::make_shared<RoundStore>();
    run(shard);
    EXPECT_EQ(shard.store->size() > 0, i == 0);
    ASSERT_TRUE(merged->add(*shard.store));
  }
  SynthOptions merge = options;
  merge.store = merged;
  expectSameSearch(one, run(merge));
}

INSTANTIATE_TEST_SUITE_P(Strategies, SpreadSearch, ::testing::Values(false, true),
                         [](const auto& p) { return p.param ? "Genetic" : "Multistart"; });

}  // namespace
}  // namespace modsynth::synth
