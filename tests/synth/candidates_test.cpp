// The discrete search space: fewest joints first, alphabet and stock respected,
// actuators ordered by non-increasing continuous torque, base grids multiplied out.
#include "modsynth/synth/candidates.hpp"

#include <algorithm>
#include <climits>
#include <set>

#include <gtest/gtest.h>

#include "modsynth/model/module_interfaces.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::synth {
namespace {

task::TaskSpec hebiSearch(const std::string& robot, const std::string& base = "") {
  return task::readTaskText("format: 1\ncatalog: hebi-x\nrobot: " + robot + "\n" + base +
                                "targets:\n  - position: [0.3, 0, 0.2]\n",
                            "c.yaml");
}

TEST(Candidates, DhSearchIsOneSequencePerDofInIncreasingOrder) {
  const auto t = task::readTaskText("format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 4}}\n"
                                    "targets:\n  - position: [0.3, 0, 0.2]\n", "c.yaml");
  const auto c = enumerateCandidates(t);
  ASSERT_EQ(c.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c[i].dof, 2 + i);
    EXPECT_EQ(c[i].modules, std::vector<std::string>(2 + i, "dh-module"));
  }
}

TEST(Candidates, HebiSequencesRespectAlphabetStockAndTorqueOrder) {
  const auto t = hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link], stock: {X5-9: 1}}");
  const auto c = enumerateCandidates(t);
  const model::Catalog& cat = t.catalog;
  // 2 joints: (X5-9, X5-4), (X5-4, X5-4); 3 joints: (X5-9, X5-4, X5-4), (X5-4 x3).
  ASSERT_EQ(c.size(), 4u);
  for (const auto& cand : c) {
    double last = 1e9;
    int x59 = 0;
    for (const auto& m : cand.modules) {
      const auto* spec = cat.find(m);
      ASSERT_NE(spec, nullptr);
      if (spec->type != model::ModuleType::Actuator) continue;
      EXPECT_LE(spec->continuous_torque, last) << "torque increases towards the tip";
      last = spec->continuous_torque;
      x59 += m == "X5-9";
      EXPECT_TRUE(m == "X5-9" || m == "X5-4") << m << " is not in the alphabet";
    }
    EXPECT_LE(x59, 1) << "stock of X5-9 exceeded";
    EXPECT_EQ(cand.modules.back(), "end-effector");
  }
  EXPECT_EQ(c[0].dof, 2);
  EXPECT_EQ(c[3].dof, 3);
  EXPECT_TRUE(std::is_sorted(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.dof < b.dof; }));
}

// Brackets the alphabet names join two actuators in place of a link: every sequence
// with each choice of link or bracket per gap that mounts and keeps to the stock, the
// all-link one first; none without them named (the default alphabet has none).
TEST(Candidates, BracketsTheAlphabetNamesJoinActuatorsInPlaceOfLinks) {
  const auto plain = enumerateCandidates(hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link]}"));
  const auto t = hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link, X5LightLeft, X5LightRight], "
                            "stock: {X5LightLeft: 1}}");
  const auto c = enumerateCandidates(t);
  const auto count = [](const Candidate& k, const std::string& m) {
    return std::count(k.modules.begin(), k.modules.end(), m);
  };
  std::set<std::vector<std::string>> seen;
  int with_bracket = 0;
  for (const auto& k : c) {
    EXPECT_FALSE(model::firstMisfit(t.catalog, k.modules)) << k.modules[1];
    EXPECT_LE(count(k, "X5LightLeft"), 1) << "stock of X5LightLeft exceeded";
    EXPECT_TRUE(seen.insert(k.modules).second) << "a sequence twice";
    with_bracket += count(k, "X5LightLeft") + count(k, "X5LightRight") > 0;
    // Every gap between two actuators holds exactly one link or bracket; a link before the tool.
    int actuators = 0, joins = 0;
    for (std::size_t i = 0; i + 1 < k.modules.size(); ++i) {
      const auto type = t.catalog.find(k.modules[i])->type;
      actuators += type == model::ModuleType::Actuator;
      joins += type != model::ModuleType::Actuator;
    }
    EXPECT_EQ(actuators, k.dof);
    EXPECT_EQ(joins, k.dof);
    EXPECT_EQ(k.modules[k.modules.size() - 2], "link");
  }
  // Each plain sequence is still there, and before its bracket variants.
  for (const auto& p : plain) EXPECT_TRUE(seen.count(p.modules)) << p.modules[0];
  EXPECT_GT(with_bracket, 0);
  EXPECT_EQ(c.size() - with_bracket, plain.size());
  // 2 joints: 3 actuator pairs x (link, left, right); 3 joints: 4 triples x (9 joins
  // less the 1 with two X5LightLeft) = 8; the X5 brackets mount between any two X5s.
  EXPECT_EQ(c.size(), 3u * 3u + 4u * 8u);
  EXPECT_TRUE(enumerateCandidates(hebiSearch("{dof: {min: 2, max: 2}}")).size() > 0);
  for (const auto& k : enumerateCandidates(hebiSearch("{dof: {min: 2, max: 2}}")))
    for (const auto& m : k.modules) EXPECT_NE(t.catalog.find(m)->type, model::ModuleType::Bracket) << m;
}

// order: any adds the sequences whose torque rises toward the tip; the strongest-first
// ones keep their places ahead of them among sequences of equal mass.
TEST(Candidates, AnyOrderAddsTheSequencesWithAStrongerActuatorFurtherOut) {
  const auto first = enumerateCandidates(hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link]}"));
  const auto any = enumerateCandidates(hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link], order: any}"));
  EXPECT_EQ(first.size(), 3u + 4u);  // non-increasing pairs and triples of two types
  EXPECT_EQ(any.size(), 4u + 8u);    // every pair and triple
  std::set<std::vector<std::string>> all;
  for (const auto& k : any) EXPECT_TRUE(all.insert(k.modules).second);
  for (const auto& k : first) EXPECT_TRUE(all.count(k.modules)) << k.modules[0];
  EXPECT_TRUE(all.count({"X5-4", "link", "X5-9", "link", "end-effector"}));
  try {
    hebiSearch("{dof: {min: 2, max: 3}, order: weakest-first}");
    ADD_FAILURE() << "an unknown order was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("robot.order: expected strongest-first or any, got 'weakest-first'"),
              std::string::npos)
        << e.what();
  }
}

// A sequence whose module carries more than its limit at the shortest links is left out:
// an X5-9 that is not last carries at least a link, an actuator, a link and the tool.
TEST(Candidates, ASequenceNoLinkLengthLetsCarryItsLoadsIsLeftOut) {
  const std::string alphabet = "{dof: {min: 2, max: 3}, alphabet: [X5-9, X5-4, link]";
  ASSERT_EQ(enumerateCandidates(hebiSearch(alphabet + "}")).size(), 7u);
  const auto c = enumerateCandidates(hebiSearch(alphabet + ", max_carried_mass: {X5-9: 0.7}}"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].modules, (std::vector<std::string>{"X5-4", "link", "X5-4", "link", "end-effector"}));
  EXPECT_EQ(c[1].dof, 3);
  // At 0.8 kg an X5-9 may carry an X5-4 (0.783 kg at the shortest links), not two.
  const auto more = enumerateCandidates(hebiSearch(alphabet + ", max_carried_mass: {X5-9: 0.8}}"));
  ASSERT_EQ(more.size(), 3u);
  EXPECT_EQ(more[0].modules, (std::vector<std::string>{"X5-4", "link", "X5-4", "link", "end-effector"}));
  EXPECT_EQ(more[1].modules, (std::vector<std::string>{"X5-9", "link", "X5-4", "link", "end-effector"}));
  EXPECT_EQ(more[2].dof, 3);
  EXPECT_EQ(std::count(more[2].modules.begin(), more[2].modules.end(), "X5-9"), 0);
}

TEST(Candidates, BaseGridMultipliesEverySequence) {
  const auto t = hebiSearch("{modules: [X5-9, link, X5-4, link, end-effector]}",
                            "base: {position: [0, 0, 0.1], grid: {x: [0, 0.2], y: [0, 0.1, 0.2], yaw_deg: [0, 90]}}\n");
  const auto c = enumerateCandidates(t);
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c.back().chain_options.base.position, Eigen::Vector3d(0.2, 0.2, 0.1));
  EXPECT_NEAR(c.back().chain_options.base.rpy.z(), M_PI / 2, 1e-12);
  EXPECT_FALSE(c[0].base_label.empty());
}

}  // namespace
}  // namespace modsynth::synth

namespace modsynth::synth {
namespace {

// The levels one by one list what the whole enumeration lists, in its order; a level
// over the limit is not listed (the genetic search takes it), and the enumeration says so.
TEST(Candidates, LevelsOverTheLimitAreNotListed) {
  const auto t = hebiSearch("{dof: {min: 2, max: 3}, alphabet: [X8-9, X5-9, X5-4, link], order: any}",
                            "base:\n  grid: {x: [0, 0.2], y: [0], yaw_deg: [0, 90]}\n");
  const auto all = enumerateCandidates(t);
  std::vector<Candidate> joined;
  for (const int dof : candidateLevels(t)) {
    const auto level = levelCandidates(t, dof, INT_MAX);
    ASSERT_TRUE(level.has_value());
    joined.insert(joined.end(), level->begin(), level->end());
  }
  ASSERT_EQ(joined.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(joined[i].modules, all[i].modules);
    EXPECT_EQ(joined[i].base_label, all[i].base_label);
  }
  // 3 actuators in any order: 27 sequences of 3 joints on 4 placements.
  EXPECT_EQ(levelCandidates(t, 3, 108)->size(), 108u);
  EXPECT_FALSE(levelCandidates(t, 3, 107).has_value());
  EXPECT_THROW(enumerateCandidates(t, 107), std::length_error);
}

}  // namespace
}  // namespace modsynth::synth
