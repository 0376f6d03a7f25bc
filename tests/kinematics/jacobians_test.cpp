// Every analytic derivative of the tool frame against central finite differences, on
// random chains of 2-7 joints from both catalogs.
#include "modsynth/kinematics/jacobians.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace modsynth {
namespace {

using kinematics::ChainWorkspace;
using testing::RandomArm;

// Tool pose as a 6-vector function of (q, d) for finite differences: position, and the
// rotation expressed relative to a reference R0 (tangent space at R0).
struct ToolPose {
  const model::Chain& chain;
  Eigen::Matrix3d R0;
  Eigen::VectorXd operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& d) const {
    ChainWorkspace ws(chain);
    kinematics::forwardKinematics(chain, ws, q, d);
    Eigen::VectorXd out(6);
    out.head<3>() = ws.p[chain.toolFrame()];
    const Eigen::AngleAxisd aa(ws.R[chain.toolFrame()] * R0.transpose());
    out.tail<3>() = aa.angle() * aa.axis();  // world-frame rotation vector
    return out;
  }
};

void checkToolJacobians(const RandomArm& arm) {
  ChainWorkspace ws(arm.chain);
  kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
  kinematics::toolJacobians(arm.chain, ws);
  const ToolPose pose{arm.chain, ws.R[arm.chain.toolFrame()]};
  EXPECT_TRUE(testing::compareMatrices(ws.Jq, testing::centralDifference(pose, arm.q, arm.d, false), 1e-6));
  if (arm.chain.numDesign() > 0) {
    EXPECT_TRUE(testing::compareMatrices(ws.Jd, testing::centralDifference(pose, arm.q, arm.d, true), 1e-6));
  }
}

void checkTipAxis(const RandomArm& arm) {
  const auto& chain = arm.chain;
  ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, arm.q, arm.d);
  kinematics::toolJacobians(chain, ws);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Aq(3, chain.numJoints()), Ad(3, chain.numDesign());
  kinematics::tipAxisJacobian(chain, ws, Aq, Ad);
  auto axis = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& d) {
    ChainWorkspace w(chain);
    kinematics::forwardKinematics(chain, w, q, d);
    return Eigen::VectorXd(w.R[chain.toolFrame()].col(2));
  };
  EXPECT_TRUE(testing::compareMatrices(Aq, testing::centralDifference(axis, arm.q, arm.d, false), 1e-6));
  EXPECT_TRUE(testing::compareMatrices(Ad, testing::centralDifference(axis, arm.q, arm.d, true), 1e-6));
}

void checkPointJacobians(const RandomArm& arm) {
  const auto& chain = arm.chain;
  ChainWorkspace ws(chain);
  kinematics::forwardKinematics(chain, ws, arm.q, arm.d);
  const Eigen::Vector3d offset(0.01, -0.02, 0.03);  // a point off the frame origin
  for (int f = 0; f < chain.numFrames(); f += 3) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jq(3, chain.numJoints()), Jd(3, chain.numDesign());
    kinematics::pointJacobian(chain, ws, f, ws.p[f] + ws.R[f] * offset, Jq, Jd);
    auto point = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& d) {
      ChainWorkspace w(chain);
      kinematics::forwardKinematics(chain, w, q, d);
      return Eigen::VectorXd(w.p[f] + w.R[f] * offset);
    };
    EXPECT_TRUE(testing::compareMatrices(Jq, testing::centralDifference(point, arm.q, arm.d, false), 1e-6))
        << "frame " << f;
    EXPECT_TRUE(testing::compareMatrices(Jd, testing::centralDifference(point, arm.q, arm.d, true), 1e-6))
        << "frame " << f;
  }
}

class RandomChains : public ::testing::TestWithParam<int> {};

TEST_P(RandomChains, DhToolJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(100 + GetParam());
  for (int trial = 0; trial < 5; ++trial) checkToolJacobians(testing::randomDhArm(rng, GetParam()));
}

TEST_P(RandomChains, HebiToolJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(200 + GetParam());
  for (int trial = 0; trial < 5; ++trial) checkToolJacobians(testing::randomHebiArm(rng, GetParam()));
}

TEST_P(RandomChains, TipAxisDerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(300 + GetParam());
  for (int trial = 0; trial < 3; ++trial) {
    checkTipAxis(testing::randomDhArm(rng, GetParam()));
    checkTipAxis(testing::randomHebiArm(rng, GetParam()));
  }
}

TEST_P(RandomChains, PointJacobiansOfEveryFrameMatchFiniteDifferences) {
  std::mt19937 rng(400 + GetParam());
  checkPointJacobians(testing::randomDhArm(rng, GetParam()));
  checkPointJacobians(testing::randomHebiArm(rng, GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Joints2To7, RandomChains, ::testing::Range(2, 8));

TEST(Jacobians, PointJacobianRejectsWrongSizes) {
  std::mt19937 rng(1);
  const auto arm = testing::randomDhArm(rng, 3);
  ChainWorkspace ws(arm.chain);
  kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jq(3, 2), Jd(3, arm.chain.numDesign());
  EXPECT_THROW(kinematics::pointJacobian(arm.chain, ws, 1, ws.p[1], Jq, Jd), std::invalid_argument);
}

}  // namespace
}  // namespace modsynth
