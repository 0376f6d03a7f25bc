// Joint elimination's merge: the modules it leaves (dh: the first module of the pair;
// actuators: the links between and the weaker actuator), the design values it carries,
// and, where the segment between the two joints is the identity, the merged arm's tool
// pose equal to the original's at the merged angles (the merge is then exact).
#include "modsynth/synth/joint_merge.hpp"

#include <random>

#include <gtest/gtest.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/catalog_reader.hpp"

namespace modsynth::synth {
namespace {

// The dh module without its fixed offset: a zero link with zero twist is the identity.
const char* kNoOffsetDh = R"(format: 1
name: dh0
modules:
  - {name: m, type: dh-module, offset: 0.0, twist: {min: -3.2, max: 3.2}}
)";

TEST(JointMerge, AnIdentitySegmentMergesExactly) {
  const model::Catalog cat = task::readCatalog(kNoOffsetDh, "dh0.yaml");
  model::ChainOptions o;
  o.link_length = {0.0, 1.0};
  const model::Chain chain = model::buildChain(cat, {"m", "m", "m", "m"}, o);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j + 1 < chain.numJoints(); ++j) {
    Eigen::VectorXd d(chain.numDesign());
    for (int v = 0; v < d.size(); ++v) d[v] = 0.5 + 0.4 * u(rng);
    // The segment between joints j and j + 1: module j's link and twist, set to zero.
    for (int v = 0; v < chain.numDesign(); ++v)
      if (chain.design[v].name.rfind("link_" + std::to_string(j + 1) + ".", 0) == 0) d[v] = 0.0;
    const auto merged = mergeJoints(cat, chain, j);
    ASSERT_TRUE(merged.has_value());
    ASSERT_EQ(merged->modules.size(), 3u);
    const model::Chain reduced = model::buildChain(cat, merged->modules, o);
    const Eigen::VectorXd dr = carryDesign(chain, d, reduced, merged->origin);
    ASSERT_EQ(dr.size(), reduced.numDesign());
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(4);
      for (int k = 0; k < 4; ++k) q[k] = 3.0 * u(rng);
      kinematics::ChainWorkspace wa(chain), wb(reduced);
      kinematics::forwardKinematics(chain, wa, q, d);
      kinematics::forwardKinematics(reduced, wb, mergeAngles(q, j), dr);
      EXPECT_LT((wa.p[chain.toolFrame()] - wb.p[reduced.toolFrame()]).norm(), 1e-12) << "j " << j;
      EXPECT_LT((wa.R[chain.toolFrame()] - wb.R[reduced.toolFrame()]).norm(), 1e-12) << "j " << j;
    }
  }
}

TEST(JointMerge, ActuatorsKeepTheStrongerAndDropTheLinkBetween) {
  const model::Catalog hebi = task::loadBuiltinCatalog("hebi-x");
  model::ChainOptions o;
  o.link_length = {0.05, 0.5};
  const model::Chain chain =
      model::buildChain(hebi, {"X5-4", "link", "X8-9", "link-inline", "X5-1", "link", "end-effector"}, o);
  const auto first = mergeJoints(hebi, chain, 0);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->modules, (std::vector<std::string>{"X8-9", "link-inline", "X5-1", "link", "end-effector"}));
  EXPECT_EQ(first->origin, (std::vector<int>{2, 3, 4, 5, 6}));
  const auto second = mergeJoints(hebi, chain, 1);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->modules, (std::vector<std::string>{"X5-4", "link", "X8-9", "link", "end-effector"}));
  EXPECT_FALSE(mergeJoints(hebi, chain, 2).has_value());  // there is no joint 4

  // The links that stay keep their extension and twist; the one taken out is gone.
  Eigen::VectorXd d = chain.designLower();
  for (int v = 0; v < d.size(); ++v) d[v] = 0.1 + 0.01 * v;
  const model::Chain reduced = model::buildChain(hebi, second->modules, o);
  const Eigen::VectorXd dr = carryDesign(chain, d, reduced, second->origin);
  ASSERT_EQ(reduced.numDesign(), 4);  // link_1 and link_2, each extension and twist
  EXPECT_EQ(dr[0], d[0]);
  EXPECT_EQ(dr[1], d[1]);
  EXPECT_EQ(dr[2], d[4]);  // the last link of the original (its link_3)
  EXPECT_EQ(dr[3], d[5]);
  EXPECT_TRUE(mergeAngles(Eigen::Vector3d(0.1, 0.2, 0.4), 1).isApprox(Eigen::Vector2d(0.1, 0.6)));
}

}  // namespace
}  // namespace modsynth::synth
