// The genetic search's genomes against the enumeration: on a level small enough to list,
// the candidates that all genomes stand for are exactly the ones enumerateCandidates
// lists (two constructions of the same space), with and without the strongest-first
// order; crossover and mutation keep every gene in range.
#include "modsynth/synth/assembly_space.hpp"

#include <climits>
#include <set>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::synth {
namespace {

task::TaskSpec bracketTask(const std::string& order) {
  return task::readTaskText(
      "format: 1\ncatalog: hebi-x\nrobot:\n  dof: {min: 3, max: 3}\n" + order +
          "  alphabet: [X8-9, X5-9, X5-4, link, X5LightLeft, X5LightRight, end-effector]\n"
          "  stock: {X8-9: 1, link: 3, X5LightRight: 1}\n"
          "base:\n  grid: {x: [0, 0.2], y: [0], yaw_deg: [0, 90]}\n"
          "targets:\n  - position: [0.3, 0, 0.2]\n",
      "a.yaml");
}

using Key = std::pair<std::vector<std::string>, std::string>;  // modules, base placement

std::set<Key> fromGenomes(const task::TaskSpec& task, int dof) {
  const AssemblySpace space(task, dof);
  const int acts = static_cast<int>(moduleChoices(task).actuators.size());
  const int joiners = 3;  // the link and two brackets
  std::set<Key> out;
  AssemblyGenome g;
  g.actuators.assign(dof, 0);
  g.joins.assign(dof - 1, 0);
  // Every genome: count in mixed radix over (actuators, joins, placement).
  int total = placementCount(task);
  for (int i = 0; i < dof; ++i) total *= acts;
  for (int i = 0; i + 1 < dof; ++i) total *= joiners;
  for (int code = 0; code < total; ++code) {
    int rest = code;
    for (int& a : g.actuators) a = rest % acts, rest /= acts;
    for (int& j : g.joins) j = rest % joiners, rest /= joiners;
    g.placement = rest;
    if (auto c = space.candidate(g)) out.insert({c->modules, c->base_label});
  }
  return out;
}

TEST(AssemblySpace, GenomesStandForExactlyTheEnumeratedCandidates) {
  for (const std::string order : {"", "  order: any\n"}) {
    const task::TaskSpec task = bracketTask(order);
    const auto listed = levelCandidates(task, 3, INT_MAX);
    ASSERT_TRUE(listed.has_value());
    std::set<Key> enumerated;
    for (const Candidate& c : *listed) enumerated.insert({c.modules, c.base_label});
    EXPECT_EQ(enumerated.size(), listed->size()) << "the enumeration lists a candidate twice";
    EXPECT_GT(enumerated.size(), 20u);
    EXPECT_EQ(fromGenomes(task, 3), enumerated) << "order: '" << order << "'";
  }
}

// The level's one reach bound (what proves a target out of reach when the level is too
// large to list) holds for every candidate's own bound, and is not far beyond the best.
TEST(AssemblySpace, ItsReachBoundHoldsForEveryCandidate) {
  const task::TaskSpec task = bracketTask("  order: any\n");
  const model::ReachBound space = AssemblySpace(task, 3).reachBound();
  double farthest = 0.0;
  const auto listed = levelCandidates(task, 3, INT_MAX);
  ASSERT_TRUE(listed.has_value());
  for (const Candidate& c : *listed) {
    const model::ReachBound b = model::reachBound(model::buildChain(task.catalog, c.modules, c.chain_options));
    EXPECT_LE(b.radius, space.radius + 1e-12) << c.base_label;
    EXPECT_TRUE((b.lo.array() >= space.lo.array() - 1e-12).all() && (b.hi.array() <= space.hi.array() + 1e-12).all())
        << c.base_label;
    farthest = std::max(farthest, b.radius);
  }
  EXPECT_LT(space.radius, 1.3 * farthest);
  EXPECT_NEAR(space.lo.x(), 0.0, 1e-12);  // the grid's x: 0 and 0.2
  EXPECT_NEAR(space.hi.x(), 0.2, 1e-12);
}

// A Timor module set's level: the base, each actuator followed by one of the set's
// rigid modules or none, a tool. Every genome (actuators, joins, tool) against the
// enumeration, and the level's reach bound against each candidate's.
task::TaskSpec moduleSetTask(const std::string& set, int dof) {
  return task::readTaskText("format: 1\ncatalog: " + std::string(MODSYNTH_SOURCE_DIR) + "/data/catalogs/timor/" + set +
                                "/modules.json\nrobot: {dof: {min: " + std::to_string(dof) + ", max: " +
                                std::to_string(dof) + "}}\ntargets:\n  - position: [0.3, 0, 0.2]\n",
                            "a.yaml");
}

TEST(AssemblySpace, AModuleSetsGenomesStandForExactlyItsEnumeratedCandidates) {
  for (const auto& [set, dof, count] : {std::tuple<std::string, int, std::size_t>{"IMPROV", 2, 128},
                                        {"geometric_primitive_modules", 2, 49}}) {
    const task::TaskSpec task = moduleSetTask(set, dof);
    const auto listed = levelCandidates(task, dof, INT_MAX);
    ASSERT_TRUE(listed.has_value());
    EXPECT_EQ(listed->size(), count) << set;
    std::set<std::vector<std::string>> enumerated;
    for (const Candidate& c : *listed) {
      enumerated.insert(c.modules);
      EXPECT_EQ(model::buildChain(task.catalog, c.modules, c.chain_options).numJoints(), dof);
    }
    const ModuleChoices choices = moduleChoices(task);
    const int per = choices.joints_per_actuator, slots = dof / per;
    const int acts = static_cast<int>(choices.actuators.size()), joiners = static_cast<int>(choices.brackets.size()) + 1;
    const int tools = static_cast<int>(choices.tools.size());
    const AssemblySpace space(task, dof);
    std::set<std::vector<std::string>> genomes;
    AssemblyGenome g;
    g.actuators.assign(slots, 0);
    g.joins.assign(slots, 0);
    int total = tools;
    for (int i = 0; i < slots; ++i) total *= acts * joiners;
    for (int code = 0; code < total; ++code) {
      int rest = code;
      for (int& a : g.actuators) a = rest % acts, rest /= acts;
      for (int& j : g.joins) j = rest % joiners, rest /= joiners;
      g.tool = rest;
      if (auto c = space.candidate(g)) genomes.insert(c->modules);
    }
    EXPECT_EQ(genomes, enumerated) << set;
    const model::ReachBound bound = space.reachBound();
    for (const Candidate& c : *listed)
      EXPECT_LE(model::reachBound(model::buildChain(task.catalog, c.modules, c.chain_options)).radius,
                bound.radius + 1e-12);
  }
  // IMPROV's actuators have two joints: an odd level has no candidate, listed or drawn.
  const task::TaskSpec odd = moduleSetTask("IMPROV", 3);
  EXPECT_TRUE(levelCandidates(odd, 3, INT_MAX)->empty());
  std::mt19937_64 rng(3);
  EXPECT_FALSE(AssemblySpace(odd, 3).candidate(AssemblySpace(odd, 3).random(rng)).has_value());
}

TEST(AssemblySpace, CrossoverAndMutationKeepGenesInRange) {
  const task::TaskSpec task = bracketTask("  order: any\n");
  const AssemblySpace space(task, 3);
  std::mt19937_64 rng(7);
  int children_differing = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const AssemblyGenome a = space.random(rng), b = space.random(rng);
    AssemblyGenome child = space.crossover(a, b, rng);
    // A cut between sub-assemblies: the first from a, the last from b.
    EXPECT_EQ(child.actuators.front(), a.actuators.front());
    EXPECT_EQ(child.actuators.back(), b.actuators.back());
    EXPECT_TRUE(child.placement == a.placement || child.placement == b.placement);
    const AssemblyGenome before = child;
    space.mutate(child, rng);
    children_differing += before < child || child < before;
    for (const int x : child.actuators) EXPECT_TRUE(x >= 0 && x < 3);
    for (const int x : child.joins) EXPECT_TRUE(x >= 0 && x < 3);
    EXPECT_TRUE(child.placement >= 0 && child.placement < placementCount(task));
  }
  // Each of the 6 genes changes with chance 1/6 (to the same value a third of the time).
  EXPECT_GT(children_differing, 200);
  EXPECT_LT(children_differing, 450);
}

}  // namespace
}  // namespace modsynth::synth
