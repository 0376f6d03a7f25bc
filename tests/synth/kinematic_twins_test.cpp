// Kinematic classes and their screens: candidates that differ only in actuators of one
// housing share a class (another placement, housing or end stop makes another), a
// screen's chain has no torque or load rows, a screen's design is judged again on its
// candidate's own chain, and in the candidate loop a screen that reaches every target is
// followed at once by its members, while one that gives up takes its members with it
// unsearched.
#include "modsynth/synth/kinematic_twins.hpp"

#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "modsynth/constraints/waypoint_model.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/synth/candidate_search.hpp"
#include "modsynth/synth/design_problem.hpp"
#include "modsynth/task/task_reader.hpp"
#include "twelve_candidates.hpp"

namespace modsynth::synth {
namespace {

TEST(KinematicTwins, ActuatorsOfOneHousingOnOnePlacementShareAClass) {
  const auto task = task::readTaskText(kTwelveCandidates, "t.yaml");
  const std::vector<Candidate> all = enumerateCandidates(task);
  ASSERT_EQ(all.size(), 12u);
  const std::vector<TwinClass> classes = kinematicClasses(task.catalog, all);
  ASSERT_EQ(classes.size(), 4u);  // one per placement
  for (const TwinClass& k : classes) {
    ASSERT_EQ(k.size(), 3u);
    for (const int i : k) EXPECT_EQ(all[i].base_label, all[k.front()].base_label);
    for (std::size_t j = 1; j < k.size(); ++j) EXPECT_LT(k[j - 1], k[j]);  // in list order
  }
  EXPECT_LT(classes[0].front(), classes[1].front());

  // Other end stops make another housing: no two candidates are twins any more.
  task::TaskSpec stops = task;
  for (model::ModuleSpec& m : stops.catalog.modules)
    if (m.name == "X5-4") m.position_limits = {-1.0, 1.0};
  EXPECT_EQ(kinematicClasses(stops.catalog, all).size(), 12u);
}

TEST(KinematicTwins, AScreensChainHasNoTorqueOrLoadRows) {
  auto task = task::readTaskText(kTwelveCandidates, "t.yaml");
  for (model::ModuleSpec& m : task.catalog.modules)
    if (m.type == model::ModuleType::Actuator) m.max_carried_mass = 5.0;
  const Candidate c = enumerateCandidates(task).front();
  model::Chain chain = model::buildChain(task.catalog, c.modules, c.chain_options);
  ASSERT_FALSE(chain.carried_limits.empty());
  const scene::Scene scene(task);
  auto rowsOf = [&](const model::Chain& ch, constraints::RowKind kind) {
    const constraints::WaypointModel m(ch, task, scene);
    int n = 0;
    for (int r = 0; r < m.numPathRows(); ++r) n += m.rowKind(nullptr, r) == kind;
    return n;
  };
  EXPECT_EQ(rowsOf(chain, constraints::RowKind::Torque), 2);
  EXPECT_GT(rowsOf(chain, constraints::RowKind::CarriedMass), 0);
  const int clearance = rowsOf(chain, constraints::RowKind::Obstacle) + rowsOf(chain, constraints::RowKind::SelfCollision);
  dropTorqueAndLoadLimits(chain);
  for (const auto& j : chain.joints) EXPECT_EQ(j.continuous_torque, 0.0);
  EXPECT_TRUE(chain.carried_limits.empty());
  EXPECT_EQ(rowsOf(chain, constraints::RowKind::Torque), 0);
  EXPECT_EQ(rowsOf(chain, constraints::RowKind::CarriedMass), 0);
  EXPECT_EQ(rowsOf(chain, constraints::RowKind::Obstacle) + rowsOf(chain, constraints::RowKind::SelfCollision),
            clearance);  // the rows the class shares stay
}

// A design a screen found (a pose of X5-1 arm that puts its tool on the target) made
// again on the candidate's own chain: with a 2 kg payload the X5-1's 1.3 N m do not hold
// it there, so it reaches nothing; without one it reaches the target and its chain
// carries the actuators' limits again.
TEST(KinematicTwins, AScreensDesignIsJudgedAgainOnItsOwnChain) {
  const char* text = R"(format: 1
catalog: hebi-x
robot: {dof: {min: 2, max: 2}, alphabet: [X5-1, link, end-effector]}
targets:
  - position: [0.3, 0.0, 0.2]
payload: 2.0
)";
  auto heavy = task::readTaskText(text, "t.yaml");
  const Candidate c = enumerateCandidates(heavy).front();
  const model::Chain own = model::buildChain(heavy.catalog, c.modules, c.chain_options);
  // Link 1 twisted a quarter turn lays joint 2's axis flat, so gravity loads it: with the
  // arm stretched out, 2.13 N m (statics.hpp on this chain) against the X5-1's 1.3.
  Eigen::VectorXd d = (own.designLower() + own.designUpper()) / 2.0;
  ASSERT_EQ(own.design[1].name, "link_1.twist");
  d[0] = 0.2, d[1] = M_PI / 2, d[2] = 0.1;
  const Eigen::Vector2d q(0.3, 0.0);
  kinematics::ChainWorkspace kin(own);
  kinematics::forwardKinematics(own, kin, q, d);
  heavy.targets[0].position = kin.p.back();  // the tool's place at (q, d)
  auto light = heavy;
  light.payload = 0.0;
  for (const auto* task : {&heavy, &light}) {
    const Candidate placed = enumerateCandidates(*task).front();
    const scene::Scene scene(*task);
    model::Chain screen = model::buildChain(task->catalog, placed.modules, placed.chain_options);
    dropTorqueAndLoadLimits(screen);
    const constraints::WaypointModel model(screen, *task, scene);
    const DesignProblem problem(model);
    ProblemWorkspace ws(problem);
    const Design found = makeDesign(placed, screen, problem, problem.pathThrough(d, {q}), ws);
    ASSERT_EQ(found.reached, std::vector<int>{0});  // the screen's rows hold
    const std::optional<Design> again = onOwnChain(*task, scene, found);
    if (task == &heavy) {
      EXPECT_FALSE(again.has_value());
    } else {
      ASSERT_TRUE(again.has_value());
      EXPECT_EQ(again->reached, std::vector<int>{0});
      for (const auto& j : again->chain.joints) EXPECT_EQ(j.continuous_torque, 1.3);
    }
  }
}

// A strategy that only reports and honours screens. A screen of the class whose first
// member is `reaching` reaches every target in its first round; other screens' starts end
// at residual 2 (one minimum: given up after 48 starts). Candidate `solver` solves in its
// first round; the others end at residual 3. Rounds are recorded per screen (by its first
// member) and per candidate (by its place in the list).
class ScreenScript : public SearchStrategy {
 public:
  ScreenScript(const std::vector<Candidate>& all, int reaching, int solver)
      : all_(all), reaching_(reaching), solver_(solver) {}
  std::string name() const override { return "screen-script"; }
  int roundsPerCandidate(const SynthOptions& o) const override { return o.max_rounds; }
  bool screens() const override { return true; }
  std::unique_ptr<CandidateSearch> begin(const CandidateContext& c) const override {
    int place = 0;
    while (all_.at(place).modules != c.candidate.modules || all_.at(place).base_label != c.candidate.base_label) ++place;
    if (c.screen) EXPECT_GE(c.index, static_cast<int>(all_.size())) << "a screen's streams are no candidate's";
    else EXPECT_EQ(c.index, place) << "a candidate keeps its place's streams";
    return std::make_unique<Rounds>(*this, c.screen, place);
  }
  mutable std::map<int, int> screen_rounds, candidate_rounds;

 private:
  struct Rounds : CandidateSearch {
    Rounds(const ScreenScript& script, bool is_screen, int at) : s(script), screen(is_screen), place(at) {}
    RoundOutcome round(int r, const run::Termination&) override {
      ++(screen ? s.screen_rounds : s.candidate_rounds)[place];
      RoundOutcome out;
      out.starts = 8;
      if (screen && place == s.reaching_ && r == 0) {
        out.converged = 1;
        out.best_cost = 0.0;
        return out;
      }
      if (!screen && place == s.solver_ && r == 0) {
        out.solved = Design{};
        out.solved->candidate = s.all_.at(place);
        return out;
      }
      out.best_cost = screen ? 2.0 : 3.0;
      out.minima.assign(8, out.best_cost);
      return out;
    }
    const ScreenScript& s;
    const bool screen;
    const int place;
  };
  const std::vector<Candidate>& all_;
  int reaching_, solver_;
};

TEST(KinematicTwins, AScreenThatReachesEveryTargetIsFollowedByItsMembersAndOneThatGivesUpTakesThemAlong) {
  const auto task = task::readTaskText(kTwelveCandidates, "t.yaml");
  const scene::Scene scene(task);
  const std::vector<Candidate> all = enumerateCandidates(task);
  const std::vector<TwinClass> classes = kinematicClasses(task.catalog, all);
  ASSERT_EQ(classes.size(), 4u);
  const TwinClass& third = classes[2];
  auto run = [&](const ScreenScript& script, int keep) {
    SynthOptions o = optionsFromTask(task);
    o.keep = keep;
    o.threads = 1;  // the script counts its rounds in this process: no worker processes
    return searchCandidates(task, scene, o, script, {}, run::Termination());
  };
  {  // keep 1: the screens take their first rounds in turn; the third reaches every
     // target, its members follow at once, and its second solves: the level ends there.
    const ScreenScript script(all, third[0], third[1]);
    const SearchSummary s = run(script, 1);
    ASSERT_EQ(s.status, SearchStatus::Solved);
    EXPECT_EQ(s.designs.at(0).candidate.base_label, all[third[1]].base_label);
    EXPECT_EQ(s.designs.at(0).candidate.modules, all[third[1]].modules);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(script.screen_rounds[classes[k][0]], k < 3 ? 1 : 0) << "screen " << k;
    EXPECT_EQ(script.candidate_rounds.size(), 2u);  // only the third class's first two
    EXPECT_EQ(script.candidate_rounds[third[0]], 1);
    EXPECT_EQ(script.candidate_rounds[third[1]], 1);
    const LevelEffort& l = s.levels.at(0);
    EXPECT_EQ(l.screens, 3);
    EXPECT_EQ(l.screened, 0);  // the level's end stopped the others: nobody was screened out
    EXPECT_EQ(l.candidates, 2);
    EXPECT_EQ(l.outcome, "solved");
    EXPECT_EQ(s.seeds_started, 8 * 5);
  }
  {  // No screen reaches every target: the first two are given up on evidence (6 rounds),
     // the other two left behind after round 4, and no candidate is searched.
    const ScreenScript script(all, -1, -1);
    const SearchSummary s = run(script, 1);
    EXPECT_EQ(s.status, SearchStatus::Infeasible);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(script.screen_rounds[classes[k][0]], k < 2 ? 6 : 4) << "screen " << k;
    EXPECT_TRUE(script.candidate_rounds.empty());
    const LevelEffort& l = s.levels.at(0);
    EXPECT_EQ(l.screens, 4);
    EXPECT_EQ(l.screened, 12);
    EXPECT_EQ(l.candidates, 0);
    EXPECT_EQ(s.candidates_tried, 12);
    EXPECT_EQ(s.seeds_started, 8 * (6 + 6 + 4 + 4));
  }
  {  // Every candidate wanted (keep 2): the first design ends the race, so no screen is
     // left behind; the failing ones and the third class's other members are searched to
     // their evidence, and the other classes' members are screened out.
    const ScreenScript script(all, third[0], third[1]);
    const SearchSummary s = run(script, 2);
    ASSERT_EQ(s.status, SearchStatus::Solved);
    EXPECT_EQ(s.designs.size(), 1u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(script.screen_rounds[classes[k][0]], k == 2 ? 1 : 6) << "screen " << k;
    EXPECT_EQ(script.candidate_rounds.size(), 3u);
    for (const int i : third) EXPECT_EQ(script.candidate_rounds[i], i == third[1] ? 1 : 6);
    const LevelEffort& l = s.levels.at(0);
    EXPECT_EQ(l.screens, 4);
    EXPECT_EQ(l.screened, 9);
    EXPECT_EQ(l.candidates, 3);
    EXPECT_EQ(l.outcome, "solved");
  }
}

}  // namespace
}  // namespace modsynth::synth
