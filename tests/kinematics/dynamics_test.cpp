// Inverse dynamics of a chain (kinematics::ChainDynamics, the Newton-Euler recursion)
// against what it must equal without sharing its recursion: the static torques of
// kinematics::gravityTorques at rest, and the kinetic energy of the bodies measured by
// finite differences of their forward-kinematics poses (K = 1/2 dq^T M dq with M from
// the torques; the power the joints put in, dq . (tau - g), is dK/dt). pinocchio's
// rnea checks the written URDF's torques in tests/external.
#include "modsynth/kinematics/chain_dynamics.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/statics.hpp"
#include "test_support.hpp"

namespace modsynth {
namespace {

using kinematics::ChainDynamics;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// Kinetic energy of every link at (q, dq), from the links' world poses at q -+ h dq.
double kineticEnergy(const model::Chain& chain, const Eigen::VectorXd& d, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& dq) {
  const auto links = kinematics::linkInertials(chain, d, true);
  const double h = 1e-6;
  kinematics::ChainWorkspace a(chain), b(chain);
  kinematics::forwardKinematics(chain, a, q - h * dq, d);
  kinematics::forwardKinematics(chain, b, q + h * dq, d);
  double K = 0.0;
  for (int l = 1; l <= chain.numJoints(); ++l) {
    const int f = chain.joint_motions[l - 1] + 1;
    const auto& in = links[l];
    const Eigen::Vector3d ca = a.p[f] + a.R[f] * in.com, cb = b.p[f] + b.R[f] * in.com;
    const Eigen::Vector3d v = (cb - ca) / (2 * h);
    const Eigen::AngleAxisd turn(b.R[f] * a.R[f].transpose());
    const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * h);
    kinematics::ChainWorkspace mid(chain);
    kinematics::forwardKinematics(chain, mid, q, d);
    const Eigen::Matrix3d I = mid.R[f] * in.inertia * mid.R[f].transpose();
    K += 0.5 * in.mass * v.squaredNorm() + 0.5 * w.dot(I * w);
  }
  return K;
}

TEST(ChainDynamics, AtRestTheTorquesAreTheStaticOnes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::RandomArm arm = testing::randomHebiArm(rng, 2 + trial % 5);
    const ChainDynamics dyn(arm.chain, arm.d, kGravity);
    kinematics::ChainWorkspace ws(arm.chain);
    kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
    kinematics::gravityTorques(arm.chain, ws, kGravity, false);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(arm.q.size());
    EXPECT_TRUE(testing::compareMatrices(dyn.torques(arm.q, zero, zero), ws.tau, 1e-9));
  }
}

TEST(ChainDynamics, TheMassMatrixGivesTheBodiesKineticEnergy) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::RandomArm arm = testing::randomHebiArm(rng, 2 + trial % 5);
    const int n = arm.chain.numJoints();
    const ChainDynamics dyn(arm.chain, arm.d, Eigen::Vector3d::Zero());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i) M.col(i) = dyn.torques(arm.q, zero, Eigen::VectorXd::Unit(n, i));
    EXPECT_TRUE(testing::compareMatrices(M, M.transpose(), 1e-10));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    const Eigen::VectorXd dq = testing::uniformIn(rng, Eigen::VectorXd::Constant(n, -2), Eigen::VectorXd::Constant(n, 2));
    const double K = kineticEnergy(arm.chain, arm.d, arm.q, dq);
    EXPECT_NEAR(0.5 * dq.dot(M * dq), K, 1e-6 * std::max(1e-3, K));
  }
}

TEST(ChainDynamics, TheJointsPowerIsTheRateOfKineticEnergy) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::RandomArm arm = testing::randomHebiArm(rng, 2 + trial % 5);
    const int n = arm.chain.numJoints();
    const ChainDynamics dyn(arm.chain, arm.d, kGravity);
    // q(t) = q0 + A sin(w t + phi): dq, ddq in closed form.
    const Eigen::VectorXd A = testing::uniformIn(rng, Eigen::VectorXd::Constant(n, 0.2), Eigen::VectorXd::Constant(n, 1));
    const Eigen::VectorXd W = testing::uniformIn(rng, Eigen::VectorXd::Constant(n, 0.5), Eigen::VectorXd::Constant(n, 3));
    auto q = [&](double t) { return Eigen::VectorXd(arm.q + A.cwiseProduct((W * t).array().sin().matrix())); };
    auto dq = [&](double t) { return Eigen::VectorXd(A.cwiseProduct(W).cwiseProduct((W * t).array().cos().matrix())); };
    auto ddq = [&](double t) {
      return Eigen::VectorXd(-A.cwiseProduct(W).cwiseProduct(W).cwiseProduct((W * t).array().sin().matrix()));
    };
    const double t = 0.3, h = 1e-4;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const double power = dq(t).dot(dyn.torques(q(t), dq(t), ddq(t)) - dyn.torques(q(t), zero, zero));
    auto energy = [&](double s) {
      Eigen::MatrixXd M(n, n);
      for (int i = 0; i < n; ++i)
        M.col(i) = dyn.torques(q(s), zero, Eigen::VectorXd::Unit(n, i)) - dyn.torques(q(s), zero, zero);
      return 0.5 * dq(s).dot(M * dq(s));
    };
    const double rate = (energy(t + h) - energy(t - h)) / (2 * h);
    EXPECT_NEAR(power, rate, 1e-5 * std::max(1.0, std::abs(rate)));
  }
}

// A rotor inertia (kg m^2 at the joint) adds rotor_inertia * ddq to its joint alone.
TEST(ChainDynamics, ARotorInertiaAddsToItsJointsTorque) {
  std::mt19937 rng(19);
  testing::RandomArm arm = testing::randomHebiArm(rng, 3);
  const Eigen::VectorXd dq = Eigen::Vector3d(0.3, -0.2, 0.5), ddq = Eigen::Vector3d(1.0, -2.0, 3.0);
  const Eigen::VectorXd before = ChainDynamics(arm.chain, arm.d, kGravity).torques(arm.q, dq, ddq);
  arm.chain.joints[1].rotor_inertia = 0.01;
  const Eigen::VectorXd after = ChainDynamics(arm.chain, arm.d, kGravity).torques(arm.q, dq, ddq);
  EXPECT_TRUE(testing::compareMatrices(after - before, Eigen::Vector3d(0.0, 0.01 * -2.0, 0.0), 1e-12));
}

TEST(ChainDynamics, ArmsWithoutMassesNeedNoTorque) {
  std::mt19937 rng(17);
  const testing::RandomArm arm = testing::randomDhArm(rng, 4);
  const ChainDynamics dyn(arm.chain, arm.d, kGravity);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(4);
  EXPECT_TRUE(dyn.torques(arm.q, ones, ones).isZero());
}

}  // namespace
}  // namespace modsynth
