// Static gravity torques against an independent Newton-Euler sum and a hand
// calculation, and their gradients against central finite differences.
#include "modsynth/kinematics/statics.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace modsynth {
namespace {

using kinematics::ChainWorkspace;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// Frames by composing Eigen transforms motion by motion (a second FK, not the
// library's), then a backward Newton-Euler sweep of forces and moments.
Eigen::VectorXd newtonEulerTorques(const model::Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& d,
                                   const Eigen::Vector3d& g) {
  const int F = chain.numFrames();
  std::vector<Eigen::Isometry3d> T(F, Eigen::Isometry3d::Identity());
  for (int k = 0; k + 1 < F; ++k) {
    const auto& m = chain.motions[k];
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(m.axis);
    switch (m.type) {
      case model::MotionType::Fixed: M.linear() = m.rotation; M.translation() = m.translation; break;
      case model::MotionType::Joint: M.linear() = Eigen::AngleAxisd(q[m.variable], axis).toRotationMatrix(); break;
      case model::MotionType::DesignRotation:
        M.linear() = Eigen::AngleAxisd(d[m.variable], axis).toRotationMatrix();
        break;
      case model::MotionType::DesignTranslation: M.translation() = d[m.variable] * axis; break;
    }
    T[k + 1] = T[k] * M;
  }
  // force[f], moment[f]: gravity on everything on frames >= f, moment about origin of f.
  std::vector<Eigen::Vector3d> force(F + 1, Eigen::Vector3d::Zero()), moment(F + 1, Eigen::Vector3d::Zero());
  for (int f = F - 1; f >= 0; --f) {
    const Eigen::Vector3d o = T[f].translation();
    force[f] = force[f + 1];
    moment[f] = moment[f + 1];
    if (f + 1 < F) moment[f] += (T[f + 1].translation() - o).cross(force[f + 1]);
    for (const auto& b : chain.bodies) {
      if (b.frame != f) continue;
      const double mass = b.mass + (b.mass_variable >= 0 ? b.mass_slope * d[b.mass_variable] : 0.0);
      const Eigen::Vector3d fb = mass * g;
      force[f] += fb;
      moment[f] += (T[f] * b.com - o).cross(fb);
    }
  }
  Eigen::VectorXd tau(chain.numJoints());
  for (int k = 0; k + 1 < F; ++k) {
    const auto& m = chain.motions[k];
    if (m.type != model::MotionType::Joint) continue;
    // The actuator holds the moment of everything it carries: tau = -z . n.
    tau[m.variable] = -T[k].linear().col(2).dot(moment[k + 1]);
  }
  return tau;
}

class RandomHebiChains : public ::testing::TestWithParam<int> {};

TEST_P(RandomHebiChains, GravityTorquesMatchNewtonEulerSum) {
  std::mt19937 rng(500 + GetParam());
  for (int trial = 0; trial < 5; ++trial) {
    const auto arm = testing::randomHebiArm(rng, GetParam());
    ChainWorkspace ws(arm.chain);
    kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
    kinematics::gravityTorques(arm.chain, ws, kGravity, false);
    EXPECT_TRUE(testing::compareMatrices(ws.tau, newtonEulerTorques(arm.chain, arm.q, arm.d, kGravity), 1e-12));
  }
}

TEST_P(RandomHebiChains, GravityGradientsMatchFiniteDifferences) {
  std::mt19937 rng(600 + GetParam());
  for (int trial = 0; trial < 5; ++trial) {
    const auto arm = testing::randomHebiArm(rng, GetParam());
    ChainWorkspace ws(arm.chain);
    kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
    kinematics::gravityTorques(arm.chain, ws, kGravity, true);
    auto tau = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& d) {
      ChainWorkspace w(arm.chain);
      kinematics::forwardKinematics(arm.chain, w, q, d);
      kinematics::gravityTorques(arm.chain, w, kGravity, false);
      return w.tau;
    };
    EXPECT_TRUE(testing::compareMatrices(ws.dtau_dq, testing::centralDifference(tau, arm.q, arm.d, false), 1e-6));
    EXPECT_TRUE(testing::compareMatrices(ws.dtau_dd, testing::centralDifference(tau, arm.q, arm.d, true), 1e-6));
  }
}

INSTANTIATE_TEST_SUITE_P(Joints2To7, RandomHebiChains, ::testing::Range(2, 8));

TEST(Statics, StraightHorizontalArmMatchesHandCalculation) {
  // X5-9, link, X5-4, link, end-effector with the base turned so every joint axis is
  // the world +y axis and, at q = 0 and zero twists, the links point along +x.
  const auto cat = task::loadBuiltinCatalog("hebi-x");
  model::ChainOptions o;
  o.base.rpy = Eigen::Vector3d(-M_PI / 2, 0, 0);
  o.payload = 0.5;
  const auto chain = model::buildChain(cat, {"X5-9", "link", "X5-4", "link", "end-effector"}, o);
  ASSERT_EQ(chain.numJoints(), 2);
  ASSERT_EQ(chain.numDesign(), 4);  // extension, twist for each link
  const double e1 = 0.3, e2 = 0.2;
  Eigen::VectorXd d(4);
  d << e1, 0.0, e2, 0.0;
  ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, Eigen::Vector2d::Zero(), d);
  kinematics::gravityTorques(chain, ws, kGravity, false);

  // By hand, from the catalog's figures (HEBI's): link mass 0.199 + 0.4 e with its
  // centre at mid-tube; the X5-4 housing, 0.335 kg, its centre of mass 0.0142 m behind
  // its axis (local x; the rest of the offset is along the axes or vertical); end
  // effector 0.05 kg and the 0.5 kg payload at the tip. Moments about +y of weights at
  // x > 0 are negative: tau_j = -g * sum(m * lever).
  const double g = 9.81;
  const double mL1 = 0.199 + 0.4 * e1, mL2 = 0.199 + 0.4 * e2;
  const double tip = 0.05 + 0.5;
  const double tau1 = -g * (mL1 * e1 / 2 + 0.335 * (e1 - 0.0142) + mL2 * (e1 + e2 / 2) + tip * (e1 + e2));
  const double tau2 = -g * (mL2 * e2 / 2 + tip * e2);
  EXPECT_NEAR(ws.tau[0], tau1, 1e-12);
  EXPECT_NEAR(ws.tau[1], tau2, 1e-12);
  EXPECT_NEAR(tau1, -g * (0.04785 + 0.095743 + 0.1116 + 0.275), 1e-12);  // -5.2012 N m
}

TEST(Statics, VerticalAxisCarriesNoGravityTorque) {
  std::mt19937 rng(3);
  auto arm = testing::randomDhArm(rng, 3);  // first axis = world z; dh has no masses
  ChainWorkspace ws(arm.chain);
  kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
  kinematics::gravityTorques(arm.chain, ws, kGravity, true);
  EXPECT_EQ(ws.tau.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace modsynth
