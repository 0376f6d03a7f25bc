// The written URDF, read back with urdfdom, against the chain it came from: tool pose,
// link masses and static torques agree at random configurations.
#include <random>

#include <gtest/gtest.h>

#include "modsynth/urdf/urdf_model.hpp"
#include "modsynth/urdf/urdf_writer.hpp"
#include "modsynth/kinematics/statics.hpp"
#include "test_support.hpp"

namespace modsynth::urdf {
namespace {

// Gravity torques from the URDF's links, summed here: an independent path from the
// file to the torques (no chain, no workspace).
Eigen::VectorXd urdfGravity(const UrdfModel& m, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const auto poses = m.linkPoses(q);
  Eigen::VectorXd tau(m.numRevolute());
  int qi = 0;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (!m.joints[j].revolute) continue;
    const Eigen::Vector3d axis = poses[j + 1].linear() * m.joints[j].axis, o = poses[j + 1].translation();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t l = j + 1; l < m.links.size(); ++l) moment += m.links[l].mass * (poses[l] * m.links[l].com - o);
    tau[qi++] = axis.cross(moment).dot(-g);
  }
  return tau;
}

TEST(UrdfRoundTrip, ToolPoseMassesAndTorquesMatchTheChain) {
  std::mt19937 rng(21);
  for (int joints = 2; joints <= 6; ++joints) {
    auto arm = testing::randomHebiArm(rng, joints);
    // The URDF carries no payload (a checker adds the task's); compare without it.
    for (auto& b : arm.chain.bodies)
      if (b.is_payload) b.mass = 0.0;
    const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, {}));
    ASSERT_EQ(m.numRevolute(), joints);
    const int tip = m.linkIndex("end_effector");
    ASSERT_GE(tip, 0);
    double chain_mass = 0.0, urdf_mass = 0.0;
    for (const auto& b : arm.chain.bodies) chain_mass += b.mass + (b.mass_variable >= 0 ? b.mass_slope * arm.d[b.mass_variable] : 0.0);
    for (const auto& l : m.links) urdf_mass += l.mass;
    EXPECT_NEAR(urdf_mass, chain_mass, 1e-5);
    kinematics::ChainWorkspace ws(arm.chain);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = testing::uniformIn(rng, Eigen::VectorXd::Constant(joints, -3), Eigen::VectorXd::Constant(joints, 3));
      kinematics::forwardKinematics(arm.chain, ws, q, arm.d);
      kinematics::gravityTorques(arm.chain, ws, Eigen::Vector3d(0, 0, -9.81), false);
      const Eigen::Isometry3d tool = m.linkPoses(q)[tip];
      // urdfdom writes 6 significant digits: agreement to about 1e-5.
      EXPECT_TRUE(testing::compareMatrices(tool.translation(), ws.p[arm.chain.toolFrame()], 2e-5));
      EXPECT_TRUE(testing::compareMatrices(tool.linear(), ws.R[arm.chain.toolFrame()], 2e-5));
      EXPECT_TRUE(testing::compareMatrices(urdfGravity(m, q, Eigen::Vector3d(0, 0, -9.81)), ws.tau, 1e-4));
    }
  }
}

TEST(UrdfRoundTrip, EverySegmentBecomesACylinderOfRadiusClearance) {
  std::mt19937 rng(22);
  const auto arm = testing::randomDhArm(rng, 3);
  UrdfOptions o;
  o.clearance = 0.03;
  const UrdfModel m = readUrdf(urdfText(arm.chain, arm.d, o));
  std::size_t cylinders = 0;
  for (const auto& l : m.links)
    for (const auto& c : l.cylinders) {
      ++cylinders;
      EXPECT_DOUBLE_EQ(c.radius, 0.03);
    }
  EXPECT_EQ(cylinders, arm.chain.segments.size());  // random lengths are never zero
}

}  // namespace
}  // namespace modsynth::urdf
