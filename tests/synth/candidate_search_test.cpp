// The candidate loop: bounded synthesis finds the generating DoF with either strategy,
// the thread count does not change the answer, a part fixed to the world inside an
// obstacle gives the candidate up without a start, and the termination stops a search
// with the same status whichever strategy runs; a design the caller refuses (its
// trajectory cannot be planned) sends the search on to another; a level of many
// candidates leaves the worse half behind as it goes.
#include "modsynth/synth/candidate_search.hpp"

#include <cmath>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/genetic_search.hpp"
#include "modsynth/synth/multistart_search.hpp"
#include "modsynth/task/task_reader.hpp"
#include "twelve_candidates.hpp"

namespace modsynth::synth {
namespace {

// Three points of a 2-DoF dh arm (r = 0.42, 0.35; alpha_2 = 1.1), as in data/tasks.
const char* kTask = R"(format: 1
catalog: dh
robot: {dof: {min: 2, max: 3}}
targets:
  - position: [-0.08585, 0.022156, 0.180378]
  - position: [-0.156318, 0.080359, -0.078618]
  - position: [-0.324453, 0.331469, 0.390659]
solver: {seeds: 4, time_limit: 20, rng_seed: 5}
)";

SearchSummary search(const task::TaskSpec& task, const SynthOptions& options, const SearchStrategy& strategy,
                     const run::Termination& termination = run::Termination()) {
  const scene::Scene scene(task);
  return searchCandidates(task, scene, options, strategy, {}, termination);
}

TEST(CandidateSearch, BoundedSynthesisFindsTheTwoJointDesign) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  const SearchSummary s = search(task, optionsFromTask(task), MultistartSearch());
  ASSERT_EQ(s.status, SearchStatus::Solved) << to_string(s.status);
  ASSERT_EQ(s.designs.size(), 1u);
  EXPECT_EQ(s.designs[0].chain.numJoints(), 2);
  EXPECT_EQ(s.designs[0].reached.size(), 3u);
  EXPECT_TRUE(s.unreached.empty());
}

TEST(CandidateSearch, TheGeneticStrategyRunsInTheSameLoop) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  GaOptions ga;
  ga.runs_per_candidate = 1;
  ga.generations = 3;
  ga.population = 10;
  ga.elite = 5;
  // Rounds are counted: two identical searches do the same work.
  const run::Termination limit(20.0);
  const SearchSummary a = search(task, optionsFromTask(task), GeneticSearch(ga), limit);
  const SearchSummary b = search(task, optionsFromTask(task), GeneticSearch(ga), limit);
  EXPECT_EQ(a.seeds_started, b.seeds_started);
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.designs.size(), b.designs.size());
  if (!a.designs.empty()) {
    EXPECT_EQ(a.designs[0].d, b.designs[0].d);
  }
}

TEST(CandidateSearch, ParallelStartsGiveTheSameDesignAsSerial) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  SynthOptions serial = optionsFromTask(task), parallel = serial;
  serial.threads = 1;
  parallel.threads = 3;
  const SearchSummary a = search(task, serial, MultistartSearch()), b = search(task, parallel, MultistartSearch());
  ASSERT_EQ(a.status, SearchStatus::Solved);
  ASSERT_EQ(b.status, SearchStatus::Solved);
  EXPECT_EQ(a.seeds_started, b.seeds_started);
  // The design was polished by Ipopt, and both did the same NLP work.
  EXPECT_GE(a.nlp_solves, 1);
  EXPECT_GE(a.nlp_iterations, a.nlp_solves);
  EXPECT_EQ(a.nlp_solves, b.nlp_solves);
  EXPECT_EQ(a.nlp_iterations, b.nlp_iterations);
  EXPECT_EQ(a.designs[0].d, b.designs[0].d);  // bit for bit
  ASSERT_EQ(a.designs[0].waypoints.size(), b.designs[0].waypoints.size());
  for (std::size_t k = 0; k < a.designs[0].waypoints.size(); ++k)
    EXPECT_EQ(a.designs[0].waypoints[k], b.designs[0].waypoints[k]);
}

TEST(CandidateSearch, ABaseInsideAnObstacleIsInfeasibleWithoutAStartForEveryStrategy) {
  // The first actuator's housing (0 to 0.031 m up the z axis, before its joint) is
  // fixed to the world.
  const auto task = task::readTaskText(R"(format: 1
catalog: hebi-x
robot: {modules: [X5-9, link, X5-4, link, end-effector]}
targets:
  - position: [0.3, 0.1, 0.1]
obstacles:
  - {type: sphere, center: [0, 0, 0.015], radius: 0.03}
solver: {seeds: 4, time_limit: 5}
)",
                                       "t.yaml");
  const MultistartSearch nlp;
  const GeneticSearch ga;
  for (const SearchStrategy* strategy : {static_cast<const SearchStrategy*>(&nlp), static_cast<const SearchStrategy*>(&ga)}) {
    const SearchSummary s = search(task, optionsFromTask(task), *strategy);
    EXPECT_EQ(s.status, SearchStatus::Infeasible) << strategy->name();
    EXPECT_EQ(s.seeds_started, 0) << strategy->name();
    EXPECT_TRUE(s.designs.empty()) << strategy->name();
  }
}

TEST(CandidateSearch, ACancelStopsEveryStrategyWithTheSameStatus) {
  // A target far out of reach: no strategy can solve it, so only the cancel ends it.
  const auto task = task::readTaskText(R"(format: 1
catalog: dh
robot: {dof: {min: 1, max: 2}}
link_length: {min: 0, max: 0.2}
targets:
  - position: [3, 0, 0]
)",
                                       "t.yaml");
  std::atomic<bool> cancel{true};
  const run::Termination stopped(1e9, &cancel);
  const SearchSummary nlp = search(task, optionsFromTask(task), MultistartSearch(), stopped);
  const SearchSummary ga = search(task, optionsFromTask(task), GeneticSearch(), stopped);
  EXPECT_EQ(nlp.status, SearchStatus::Stopped);
  EXPECT_EQ(ga.status, SearchStatus::Stopped);
  EXPECT_TRUE(stopped.stoppedByCancel());
  EXPECT_FALSE(stopped.stoppedByDeadline());
}

TEST(CandidateSearch, ARefusedDesignIsAMinimumAndTheSearchGoesOn) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  const SearchSummary plain = search(task, optionsFromTask(task), MultistartSearch());
  ASSERT_EQ(plain.status, SearchStatus::Solved);
  // Refusing the first design found: the search takes a later one, a different design.
  SynthOptions o = optionsFromTask(task);
  std::vector<Eigen::VectorXd> judged;
  o.accept = [&](const Design& d) {
    judged.push_back(d.d);
    return judged.size() > 1;
  };
  const SearchSummary s = search(task, o, MultistartSearch());
  ASSERT_EQ(s.status, SearchStatus::Solved);
  ASSERT_EQ(judged.size(), 2u);
  EXPECT_EQ(judged[0], plain.designs[0].d);  // the first judged is what the plain search takes
  EXPECT_EQ(s.designs[0].d, judged[1]);
  EXPECT_NE(s.designs[0].d, judged[0]);
  EXPECT_GT(s.seeds_started, plain.seeds_started);
  ASSERT_FALSE(s.levels.empty());
  int refused = 0;
  for (const auto& l : s.levels) refused += l.refused;
  EXPECT_EQ(refused, 1);
  // Refusing every design: after accept_attempts the first refused one is taken.
  SynthOptions never = optionsFromTask(task);
  never.accept_attempts = 2;
  int calls = 0;
  never.accept = [&](const Design&) { return ++calls, false; };
  const SearchSummary n = search(task, never, MultistartSearch());
  ASSERT_EQ(n.status, SearchStatus::Solved);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(n.designs[0].d, plain.designs[0].d);
  EXPECT_EQ(n.levels.back().outcome, "solved");
}

// A strategy that only reports: candidate i's starts all end at residual cost[i] (one
// local minimum, so the evidence gives a candidate up after 48 starts), and the
// candidate `solver` reaches every target in round `solve_round`. It records the rounds
// each candidate ran.
class ScriptedStrategy : public SearchStrategy {
 public:
  ScriptedStrategy(std::vector<double> cost, int solver, int solve_round, std::map<int, int>& rounds)
      : cost_(std::move(cost)), solver_(solver), solve_round_(solve_round), rounds_(rounds) {}
  std::string name() const override { return "scripted"; }
  int roundsPerCandidate(const SynthOptions& o) const override { return o.max_rounds; }
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& c) const override {
    return std::make_unique<Rounds>(*this, c.index, c.candidate);
  }

 private:
  struct Rounds : CandidateSearch {
    Rounds(const ScriptedStrategy& strategy, int index, const Candidate& candidate)
        : s(strategy), i(index), c(candidate) {}
    RoundOutcome round(int r, const run::Termination&) override {
      ++s.rounds_[i];
      RoundOutcome out;
      out.starts = 8;
      out.best_cost = s.cost_.at(i);
      if (i == s.solver_ && r == s.solve_round_) {
        out.solved = Design{};
        out.solved->candidate = c;
        return out;
      }
      out.minima.assign(8, s.cost_.at(i));
      return out;
    }
    const ScriptedStrategy& s;
    int i;
    Candidate c;
  };
  std::vector<double> cost_;
  int solver_, solve_round_;
  std::map<int, int>& rounds_;
};

TEST(CandidateSearch, ALevelOfManyCandidatesLeavesTheWorseHalfBehind) {
  const auto task = task::readTaskText(kTwelveCandidates, "t.yaml");
  ASSERT_EQ(enumerateCandidates(task).size(), 12u);
  std::vector<double> cost;
  for (int i = 0; i < 12; ++i) cost.push_back((i * 7) % 12 + 1.0);  // a permutation of 1..12
  auto rank = [&](int i) { return static_cast<int>(cost[i]) - 1; };
  // The scripted rounds count themselves in this process: no worker processes.
  auto optionsFromTask = [](const task::TaskSpec& t) {
    SynthOptions o = synth::optionsFromTask(t);
    o.threads = 1;
    return o;
  };
  {  // No candidate solves: the better six run until the evidence gives them up (6
     // rounds, 48 starts), the worse six are left behind after round 4.
    std::map<int, int> rounds;
    const SearchSummary s = search(task, optionsFromTask(task), ScriptedStrategy(cost, -1, 0, rounds));
    EXPECT_EQ(s.status, SearchStatus::Infeasible);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(rounds[i], rank(i) < 6 ? 6 : 4) << "candidate " << i;
    ASSERT_EQ(s.levels.size(), 1u);
    EXPECT_EQ(s.levels[0].candidates, 12);
    EXPECT_EQ(s.seeds_started, 8 * (6 * 6 + 6 * 4));
  }
  {  // With keep 2 a level without a design races the same way.
    std::map<int, int> rounds;
    SynthOptions o = optionsFromTask(task);
    o.keep = 2;
    search(task, o, ScriptedStrategy(cost, -1, 0, rounds));
    for (int i = 0; i < 12; ++i) EXPECT_EQ(rounds[i], rank(i) < 6 ? 6 : 4) << "candidate " << i;
  }
  {  // With keep 2 the level's first design (round 5) ends the race: the six left behind
     // after round 4 go on from their fifth round, and every candidate is searched to
     // its evidence (6 rounds).
    int solver = 0;
    while (rank(solver) != 2) ++solver;
    std::map<int, int> rounds;
    SynthOptions o = optionsFromTask(task);
    o.keep = 2;
    const SearchSummary s = search(task, o, ScriptedStrategy(cost, solver, 5, rounds));
    ASSERT_EQ(s.status, SearchStatus::Solved);
    EXPECT_EQ(s.designs.size(), 1u);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(rounds[i], 6) << "candidate " << i;
    EXPECT_EQ(s.levels.at(0).candidates, 12);
    EXPECT_EQ(s.seeds_started, 8 * 12 * 6);
  }
  {  // A candidate of the better half that solves in round 5 (its sixth) ends the level
     // there: it and the better half's candidates before it ran 6 rounds, those after it 5.
    int solver = 0;
    while (rank(solver) != 2) ++solver;
    std::map<int, int> rounds;
    const SearchSummary s = search(task, optionsFromTask(task), ScriptedStrategy(cost, solver, 5, rounds));
    ASSERT_EQ(s.status, SearchStatus::Solved);
    EXPECT_EQ(s.designs.at(0).candidate.base_label, enumerateCandidates(task)[solver].base_label);
    for (int i = 0; i < 12; ++i) {
      const int expected = rank(i) >= 6 ? 4 : (i <= solver ? 6 : 5);
      EXPECT_EQ(rounds[i], expected) << "candidate " << i;
    }
    EXPECT_EQ(s.levels.at(0).outcome, "solved");
  }
}

// A strategy that only reports, for the genetic search: a candidate's residual is 1 plus
// how many modules (and the base placement) differ from `solution`'s, which solves in
// its first round.
class DistanceStrategy : public SearchStrategy {
 public:
  DistanceStrategy(Candidate solution, std::map<std::string, int>& rounds)
      : solution_(std::move(solution)), rounds_(rounds) {}
  std::string name() const override { return "distance"; }
  int roundsPerCandidate(const SynthOptions& o) const override { return o.max_rounds; }
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& c) const override {
    return std::make_unique<Rounds>(*this, c.candidate);
  }

 private:
  struct Rounds : CandidateSearch {
    Rounds(const DistanceStrategy& strategy, const Candidate& candidate) : s(strategy), c(candidate) {}
    RoundOutcome round(int, const run::Termination&) override {
      std::string key = c.base_label;
      for (const auto& m : c.modules) key += " " + m;
      ++s.rounds_[key];
      int distance = c.base_label != s.solution_.base_label;
      for (std::size_t i = 0; i < c.modules.size(); ++i) distance += c.modules[i] != s.solution_.modules.at(i);
      RoundOutcome out;
      out.starts = 8;
      out.best_cost = 1.0 + distance;
      if (distance == 0) {
        out.solved = Design{};
        out.solved->candidate = c;
        return out;
      }
      out.minima.assign(8, out.best_cost);  // one minimum: given up after 48 starts
      return out;
    }
    const DistanceStrategy& s;
    Candidate c;
  };
  Candidate solution_;
  std::map<std::string, int>& rounds_;
};

// Five actuators in any order, the link or two brackets between them, 4 joints, four
// base placements: 5^4 * 3^3 * 4 = 67,500 genomes, too many to race.
const char* kManyCandidates = R"(format: 1
catalog: hebi-x
robot:
  dof: {min: 4, max: 4}
  order: any
  alphabet: [X8-16, X8-9, X5-9, X5-4, X5-1, link, X5LightLeft, X5LightRight, end-effector]
base: {grid: {x: [0.0, 0.1], y: [0.0, 0.1], yaw_deg: [0]}}
targets:
  - position: [0.3, 0.1, 0.2]
solver: {seeds: 8, rng_seed: 3}
)";

// DistanceStrategy counts its rounds in this process and makes designs of its own
// size: no worker processes.
SynthOptions serialOptions(const task::TaskSpec& task) {
  SynthOptions o = optionsFromTask(task);
  o.threads = 1;
  return o;
}

TEST(CandidateSearch, TheGeneticSearchTakesALevelTooLargeToRace) {
  const auto task = task::readTaskText(kManyCandidates, "t.yaml");
  ASSERT_FALSE(levelCandidates(task, 4, task::SolverSettings::kRaceLimit).has_value());
  const Candidate solution = placedCandidate(
      task, 4, {"X5-1", "X5LightLeft", "X8-16", "link", "X5-4", "X5LightRight", "X8-9", "link", "end-effector"}, 2);
  std::map<std::string, int> rounds, again;
  const SearchSummary s = search(task, serialOptions(task), DistanceStrategy(solution, rounds));
  ASSERT_EQ(s.status, SearchStatus::Solved) << s.levels.at(0).outcome;
  EXPECT_EQ(s.designs.at(0).candidate.modules, solution.modules);
  EXPECT_EQ(s.designs.at(0).candidate.base_label, solution.base_label);
  ASSERT_EQ(s.levels.size(), 1u);
  EXPECT_EQ(s.levels[0].search, "genetic");
  EXPECT_EQ(s.levels[0].outcome, "solved");
  // Far fewer candidates than the level has were built and searched, each counted once.
  EXPECT_EQ(s.levels[0].candidates, static_cast<int>(rounds.size()));
  EXPECT_LT(rounds.size(), 400u);
  RecordProperty("candidates_searched", static_cast<int>(rounds.size()));
  EXPECT_EQ(s.seeds_started, 8 * [&] { int n = 0; for (const auto& [k, r] : rounds) n += r; return n; }());
  // The same rng_seed draws the same candidates in the same order.
  search(task, serialOptions(task), DistanceStrategy(solution, again));
  EXPECT_EQ(again, rounds);
  // A level the race could take is searched genetically when the task asks for it.
  auto small = task::readTaskText(kTwelveCandidates, "t.yaml");
  small.solver.search = task::SolverSettings::Search::Genetic;
  const Candidate pick = enumerateCandidates(small).at(7);
  std::map<std::string, int> few;
  const SearchSummary g = search(small, serialOptions(small), DistanceStrategy(pick, few));
  ASSERT_EQ(g.status, SearchStatus::Solved);
  EXPECT_EQ(g.designs.at(0).candidate.base_label, pick.base_label);
  EXPECT_EQ(g.levels.at(0).search, "genetic");
}

// No candidate solves: the level ends when its generations are spent, having searched a
// population's worth of candidates each generation at most.
TEST(CandidateSearch, AGeneticLevelWithoutADesignEndsWhenItsGenerationsAreSpent) {
  const auto task = task::readTaskText(kManyCandidates, "t.yaml");
  Candidate unreachable = placedCandidate(
      task, 4, {"X5-1", "X5LightLeft", "X8-16", "link", "X5-4", "X5LightRight", "X8-9", "link", "end-effector"}, 2);
  unreachable.base_label = "nowhere";  // no candidate has it: none solves
  std::map<std::string, int> rounds;
  const SearchSummary s = search(task, serialOptions(task), DistanceStrategy(unreachable, rounds));
  EXPECT_EQ(s.status, SearchStatus::Infeasible);
  ASSERT_EQ(s.levels.size(), 1u);
  EXPECT_EQ(s.levels[0].outcome, "generations spent");
  int total = 0;
  for (const auto& [k, r] : rounds) total += r;
  RecordProperty("rounds", total);
  EXPECT_LE(total, 16 * 96);  // population x generations
  EXPECT_GT(total, 16 * 48);
}

TEST(CandidateSearch, OptionsAreValidated) {
  SynthOptions o;
  o.seeds = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("seeds"), std::string::npos);
  o.seeds = 8;
  o.accept_attempts = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("accept_attempts"), std::string::npos);
  o.accept_attempts = 1;
  o.nlp.max_restoration_iterations = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_restoration_iterations"), std::string::npos);
  o.nlp.max_restoration_iterations = 0;  // Ipopt's own lower bound
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.nlp.max_hessian_perturbation = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_hessian_perturbation"), std::string::npos);
  o.nlp.max_hessian_perturbation = std::nan("");
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace modsynth::synth
