#pragma once
// Shared test helpers: random chains from both catalogs, central finite differences,
// and a matrix comparison that prints both sides on failure (FCL's CompareMatrices).
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "modsynth/kinematics/chain_workspace.hpp"
#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/catalog_reader.hpp"

namespace modsynth::testing {

// A HEBI task with every kind of row: a tip axis, a full orientation, a sphere the arm
// meets, a far box, the ground, a payload (torque rows), two waypoints per gap.
inline const char* const kHebiTaskEveryRow = R"(format: 1
catalog: hebi-x
robot: {modules: [X8-16, link, X5-9, link, X5-4, link, end-effector]}
link_length: {min: 0.05, max: 0.5}
base: {region: {min: [-0.1, -0.1, 0], max: [0.1, 0.1, 0.1]}}
targets:
  - {position: [0.4, 0.1, 0.3], tip_axis: [0, 0, -1]}
  - {position: [0.3, -0.2, 0.2], rpy_deg: [180, 0, 30]}
  - {position: [0.2, 0.3, 0.4]}
obstacles:
  - {type: sphere, center: [0.3, 0.0, 0.2], radius: 0.1}
  - {type: box, center: [2.0, 2.0, 2.0], size: [0.2, 0.3, 0.4], rpy_deg: [10, 20, 30]}
  - {type: ground, z: -0.3}
payload: 0.2
waypoints_per_target: 2
)";

inline ::testing::AssertionResult compareMatrices(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                                                  double tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols() << " vs "
                                         << expected.rows() << "x" << expected.cols();
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max abs difference " << err << " > " << tol << "\nactual:\n"
                                       << actual << "\nexpected:\n" << expected;
}

struct RandomArm {
  model::Chain chain;
  Eigen::VectorXd q;
  Eigen::VectorXd d;
};

inline Eigen::VectorXd uniformIn(std::mt19937& rng, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd v(lo.size());
  for (int i = 0; i < lo.size(); ++i) v[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
  return v;
}

/// A random dh arm with `joints` modules, random lengths and twists, random angles.
inline RandomArm randomDhArm(std::mt19937& rng, int joints) {
  const model::Catalog cat = task::loadBuiltinCatalog("dh");
  model::ChainOptions o;
  o.link_length = {0.05, 1.0};
  RandomArm arm{model::buildChain(cat, std::vector<std::string>(joints, "dh-module"), o), {}, {}};
  arm.d = uniformIn(rng, arm.chain.designLower(), arm.chain.designUpper());
  arm.q = uniformIn(rng, Eigen::VectorXd::Constant(joints, -M_PI), Eigen::VectorXd::Constant(joints, M_PI));
  return arm;
}

/// A random HEBI arm: `joints` actuators, each followed by a link or a bracket (or
/// nothing), then the end effector; a free base and a random payload.
inline RandomArm randomHebiArm(std::mt19937& rng, int joints) {
  const model::Catalog cat = task::loadBuiltinCatalog("hebi-x");
  const std::vector<std::string> actuators = {"X5-1", "X5-4", "X5-9", "X8-3", "X8-9", "X8-16"};
  const std::vector<std::string> after = {"link",         "link-inline-output", "link-inline-input", "link-inline",
                                          "X5LightLeft",  "X5HeavyRightOutside", ""};
  std::uniform_int_distribution<std::size_t> pick_a(0, actuators.size() - 1), pick_b(0, after.size() - 1);
  std::vector<std::string> seq;
  for (int j = 0; j < joints; ++j) {
    seq.push_back(actuators[pick_a(rng)]);
    const std::string& next = after[pick_b(rng)];
    if (!next.empty()) seq.push_back(next);
  }
  seq.push_back(std::uniform_int_distribution<int>(0, 1)(rng) ? "end-effector" : "parallel-gripper");
  model::ChainOptions o;
  o.link_length = {0.05, 0.6};
  o.base.free = true;
  o.base.region_min = Eigen::Vector3d(-0.3, -0.3, 0.0);
  o.base.region_max = Eigen::Vector3d(0.3, 0.3, 0.2);
  o.base.rpy = Eigen::Vector3d(0.3, -0.2, 0.5);
  o.payload = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
  RandomArm arm{model::buildChain(cat, seq, o), {}, {}};
  arm.d = uniformIn(rng, arm.chain.designLower(), arm.chain.designUpper());
  arm.q = uniformIn(rng, Eigen::VectorXd::Constant(joints, -M_PI), Eigen::VectorXd::Constant(joints, M_PI));
  return arm;
}

/// Central finite difference of f : (q, d) -> R^m, with respect to q (which = 0) or d.
template <class F>
Eigen::MatrixXd centralDifference(F f, const Eigen::VectorXd& q, const Eigen::VectorXd& d, bool wrt_design,
                                  double h = 1e-6) {
  const Eigen::VectorXd& x0 = wrt_design ? d : q;
  Eigen::MatrixXd J;
  for (int i = 0; i < x0.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q, dp = d, dm = d;
    (wrt_design ? dp : qp)[i] += h;
    (wrt_design ? dm : qm)[i] -= h;
    const Eigen::VectorXd col = (f(qp, dp) - f(qm, dm)) / (2.0 * h);
    if (J.size() == 0) J.resize(col.size(), x0.size());
    J.col(i) = col;
  }
  return J;
}

}  // namespace modsynth::testing
