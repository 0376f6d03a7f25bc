// FK, the tool Jacobians with respect to joints AND design variables, and static
// gravity torques with their gradients, for 4- and 6-joint HEBI chains with a free base.
// See bench/README.md for figures and the command.
#include <random>

#include <benchmark/benchmark.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/jacobians.hpp"
#include "modsynth/kinematics/statics.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/task/catalog_reader.hpp"

namespace {

using namespace modsynth;

struct Arm {
  model::Chain chain;
  Eigen::VectorXd q, d;
};

Arm hebiArm(int joints) {
  const model::Catalog cat = task::loadBuiltinCatalog("hebi-x");
  std::vector<std::string> seq;
  for (int j = 0; j < joints; ++j) {
    seq.push_back(j < 2 ? "X8-16" : "X5-9");
    seq.push_back("link");
  }
  seq.push_back("end-effector");
  model::ChainOptions o;
  o.base.free = true;
  o.base.region_min = Eigen::Vector3d(-0.2, -0.2, 0.0);
  o.base.region_max = Eigen::Vector3d(0.2, 0.2, 0.1);
  o.payload = 0.3;
  Arm arm{model::buildChain(cat, seq, o), {}, {}};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  arm.q = Eigen::VectorXd::NullaryExpr(joints, [&] { return -3.0 + 6.0 * u(rng); });
  arm.d = arm.chain.designLower() + (arm.chain.designUpper() - arm.chain.designLower()) * 0.5;
  return arm;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Arm arm = hebiArm(static_cast<int>(state.range(0)));
  kinematics::ChainWorkspace ws(arm.chain);
  for (auto _ : state) {
    kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
    benchmark::DoNotOptimize(ws.p.back());
  }
}

void BM_ToolJacobians(benchmark::State& state) {
  const Arm arm = hebiArm(static_cast<int>(state.range(0)));
  kinematics::ChainWorkspace ws(arm.chain);
  kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
  for (auto _ : state) {
    kinematics::toolJacobians(arm.chain, ws);
    benchmark::DoNotOptimize(ws.Jd.data());
  }
}

// Gravity torques at one configuration, with or without their gradients.
void gravityLoop(benchmark::State& state, bool with_gradient) {
  const Arm arm = hebiArm(static_cast<int>(state.range(0)));
  kinematics::ChainWorkspace ws(arm.chain);
  kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
  const Eigen::Vector3d g(0, 0, -9.81);
  for (auto _ : state) {
    kinematics::gravityTorques(arm.chain, ws, g, with_gradient);
    benchmark::DoNotOptimize(ws.tau.data());
    benchmark::DoNotOptimize(ws.dtau_dd.data());
  }
}

void BM_GravityWithGradients(benchmark::State& state) { gravityLoop(state, true); }
void BM_GravityTorquesOnly(benchmark::State& state) { gravityLoop(state, false); }

// Everything one waypoint evaluation needs: FK + joint and design Jacobians + gravity
// torques with gradients.
void BM_AllThree(benchmark::State& state) {
  const Arm arm = hebiArm(static_cast<int>(state.range(0)));
  kinematics::ChainWorkspace ws(arm.chain);
  const Eigen::Vector3d g(0, 0, -9.81);
  for (auto _ : state) {
    kinematics::forwardKinematics(arm.chain, ws, arm.q, arm.d);
    kinematics::toolJacobians(arm.chain, ws);
    kinematics::gravityTorques(arm.chain, ws, g, true);
    benchmark::DoNotOptimize(ws.dtau_dd.data());
  }
  state.counters["motions"] = static_cast<double>(arm.chain.motions.size());
  state.counters["design_vars"] = arm.chain.numDesign();
}

// The same with a new design vector every call, so design twists pay their sin/cos
// (the first waypoint of each NLP evaluation).
void BM_AllThreeNewDesign(benchmark::State& state) {
  const Arm arm = hebiArm(static_cast<int>(state.range(0)));
  kinematics::ChainWorkspace ws(arm.chain);
  const Eigen::Vector3d g(0, 0, -9.81);
  Eigen::VectorXd d[2] = {arm.d, arm.d * 0.9};
  int flip = 0;
  for (auto _ : state) {
    kinematics::forwardKinematics(arm.chain, ws, arm.q, d[flip ^= 1]);
    kinematics::toolJacobians(arm.chain, ws);
    kinematics::gravityTorques(arm.chain, ws, g, true);
    benchmark::DoNotOptimize(ws.dtau_dd.data());
  }
}

BENCHMARK(BM_ForwardKinematics)->Arg(4)->Arg(6);
BENCHMARK(BM_ToolJacobians)->Arg(4)->Arg(6);
BENCHMARK(BM_GravityWithGradients)->Arg(4)->Arg(6);
BENCHMARK(BM_GravityTorquesOnly)->Arg(4)->Arg(6);
BENCHMARK(BM_AllThree)->Arg(4)->Arg(6);
BENCHMARK(BM_AllThreeNewDesign)->Arg(4)->Arg(6);

}  // namespace

BENCHMARK_MAIN();
