// FK of dh chains against plain Denavit-Hartenberg products written out here,
// independently of the chain model.
#include "modsynth/kinematics/forward_kinematics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace modsynth {
namespace {

// Standard DH: A_j = Rz(theta_j) Tz(d) Tx(r_j) Rx(alpha_{j+1}), alpha after the last = 0.
Eigen::Matrix4d dhProduct(const Eigen::VectorXd& theta, const std::vector<double>& r,
                          const std::vector<double>& alpha, double d) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int j = 0; j < theta.size(); ++j) {
    const double ct = std::cos(theta[j]), st = std::sin(theta[j]);
    const double ca = std::cos(alpha[j]), sa = std::sin(alpha[j]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, r[j] * ct,
         st, ct * ca, -ct * sa, r[j] * st,
         0, sa, ca, d,
         0, 0, 0, 1;
    T = T * A;
  }
  return T;
}

TEST(ForwardKinematics, DhChainMatchesPlainDhProducts) {
  std::mt19937 rng(7);
  for (int joints = 1; joints <= 7; ++joints) {
    for (int trial = 0; trial < 10; ++trial) {
      const auto arm = testing::randomDhArm(rng, joints);
      // Design layout of a dh chain: length_1, twist_1, length_2, twist_2, ..., length_n.
      ASSERT_EQ(arm.chain.numDesign(), 2 * joints - 1);
      std::vector<double> r, alpha;
      for (int j = 0; j < joints; ++j) {
        r.push_back(arm.d[2 * j]);
        alpha.push_back(j + 1 < joints ? arm.d[2 * j + 1] : 0.0);
      }
      kinematics::ChainWorkspace ws(arm.chain);
      kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
      const Eigen::Matrix4d T = dhProduct(arm.q, r, alpha, 0.055);
      const int tool = arm.chain.toolFrame();
      EXPECT_TRUE(testing::compareMatrices(ws.p[tool], T.block<3, 1>(0, 3), 1e-12));
      // The tool z axis is the last joint axis (no twist after the last link).
      EXPECT_TRUE(testing::compareMatrices(ws.R[tool].col(2), T.block<3, 1>(0, 2), 1e-12));
    }
  }
}

TEST(ForwardKinematics, TwoLinkPlanarArmHasClosedFormTip) {
  // Two dh modules, no twist: a planar arm lifted by 2 d.
  const auto cat = task::loadBuiltinCatalog("dh");
  const auto chain = model::buildChain(cat, {"dh-module", "dh-module"}, {});
  kinematics::ChainWorkspace ws(chain);
  Eigen::Vector2d q(0.3, -1.1);
  Eigen::Vector3d d(0.4, 0.0, 0.25);
  kinematics::forwardKinematics(chain, ws, q, d);
  const Eigen::Vector3d expected(0.4 * std::cos(0.3) + 0.25 * std::cos(0.3 - 1.1),
                                 0.4 * std::sin(0.3) + 0.25 * std::sin(0.3 - 1.1), 0.11);
  EXPECT_TRUE(testing::compareMatrices(ws.p[chain.toolFrame()], expected, 1e-14));
}

TEST(ForwardKinematics, RejectsWrongSizesWithBothSizesInTheMessage) {
  const auto cat = task::loadBuiltinCatalog("dh");
  const auto chain = model::buildChain(cat, {"dh-module", "dh-module"}, {});
  kinematics::ChainWorkspace ws(chain);
  try {
    kinematics::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("size 3, expected 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace modsynth
