// The synthesis loop: bounded synthesis finds the generating DoF, and the thread
// count does not change the answer.
#include "modsynth/synth/synthesizer.hpp"

#include <gtest/gtest.h>

#include "modsynth/task/task_reader.hpp"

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

TEST(Synthesizer, BoundedSynthesisFindsTheTwoJointDesign) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  const SynthSummary s = synthesize(task, optionsFromTask(task));
  ASSERT_EQ(s.status, SynthStatus::Solved) << to_string(s.status);
  ASSERT_EQ(s.designs.size(), 1u);
  EXPECT_EQ(s.designs[0].chain.numJoints(), 2);
  EXPECT_EQ(s.designs[0].reached.size(), 3u);
  EXPECT_TRUE(s.unreached.empty());
}

TEST(Synthesizer, ParallelStartsGiveTheSameDesignAsSerial) {
  const auto task = task::readTaskText(kTask, "t.yaml");
  SynthOptions serial = optionsFromTask(task), parallel = serial;
  serial.threads = 1;
  parallel.threads = 3;
  const SynthSummary a = synthesize(task, serial), b = synthesize(task, parallel);
  ASSERT_EQ(a.status, SynthStatus::Solved);
  ASSERT_EQ(b.status, SynthStatus::Solved);
  EXPECT_EQ(a.seeds_started, b.seeds_started);
  EXPECT_EQ(a.designs[0].d, b.designs[0].d);  // bit for bit
  ASSERT_EQ(a.designs[0].waypoints.size(), b.designs[0].waypoints.size());
  for (std::size_t k = 0; k < a.designs[0].waypoints.size(); ++k)
    EXPECT_EQ(a.designs[0].waypoints[k], b.designs[0].waypoints[k]);
}

TEST(Synthesizer, ABaseInsideAnObstacleIsInfeasibleWithoutAStart) {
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
  const SynthSummary s = synthesize(task, optionsFromTask(task));
  EXPECT_EQ(s.status, SynthStatus::Infeasible);
  EXPECT_EQ(s.seeds_started, 0);
  EXPECT_TRUE(s.designs.empty());
}

TEST(Synthesizer, OptionsAreValidated) {
  SynthOptions o;
  o.seeds = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("seeds"), std::string::npos);
}

}  // namespace
}  // namespace modsynth::synth
