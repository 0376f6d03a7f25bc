#include "modsynth/synth/genetic_baseline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include <nlopt.hpp>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/jacobians.hpp"
#include "modsynth/synth/design_problem.hpp"

namespace modsynth::synth {

bool GaOptions::IsValid(std::string* why) const {
  if (population < 2 || elite < 1 || elite > population) return *why = "need 1 <= elite <= population, population >= 2", false;
  if (generations < 1 || ik_restarts < 1 || ik_iterations < 1) return *why = "generations, restarts, iterations >= 1", false;
  if (!(mutation >= 0.0)) return *why = "mutation must be >= 0", false;
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

struct Individual {
  Eigen::VectorXd d;
  std::vector<Eigen::VectorXd> q;  // IK solution per target
  double cost = 1e300;             // sum of F_i
};

// IK of one target for a fixed design: least squares of position error / tolerance and
// tip-axis error / angle tolerance, L-BFGS in NLopt with our analytic gradient.
struct IkContext {
  const model::Chain* chain;
  const task::Target* target;
  const Eigen::VectorXd* d;
  kinematics::ChainWorkspace* ws;
  Eigen::Matrix<double, 3, Eigen::Dynamic>* Aq;
  Eigen::Matrix<double, 3, Eigen::Dynamic>* Ad;
};

double ikObjective(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<IkContext*>(data);
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  kinematics::forwardKinematics(*c.chain, *c.ws, q, *c.d);
  kinematics::toolJacobians(*c.chain, *c.ws);
  const int tool = c.chain->toolFrame();
  const double sp = 1.0 / c.target->tolerance.position;
  const Eigen::Vector3d e = sp * (c.ws->p[tool] - c.target->position);
  double f = e.squaredNorm();
  Eigen::VectorXd g = 2.0 * sp * c.ws->Jq.topRows<3>().transpose() * e;
  if (c.target->tip_axis) {
    const double sa = 1.0 / (c.target->tolerance.angle_deg * kDeg);
    kinematics::tipAxisJacobian(*c.chain, *c.ws, *c.Aq, *c.Ad);
    const Eigen::Vector3d a = sa * (c.ws->R[tool].col(2) - *c.target->tip_axis);
    f += a.squaredNorm();
    g += 2.0 * sa * c.Aq->transpose() * a;
  }
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  return f;
}

}  // namespace

SynthSummary synthesizeGa(const task::TaskSpec& task, const SynthOptions& options, const GaOptions& ga,
                          const ProgressFn& progress, const std::atomic<bool>* cancel) {
  std::string why;
  if (!options.IsValid(&why) || !ga.IsValid(&why)) throw std::invalid_argument("GA options: " + why);
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  SynthSummary summary;
  const auto candidates = enumerateCandidates(task);
  const int T = static_cast<int>(task.targets.size());
  Progress prog;
  prog.candidates = static_cast<int>(candidates.size());
  prog.stage = "ga";

  for (int ci = 0; ci < static_cast<int>(candidates.size()); ++ci) {
    const double deadline = elapsed() + (options.time_limit - elapsed()) / double(candidates.size() - ci);
    const Candidate& cand = candidates[ci];
    const model::Chain chain = model::buildChain(task.catalog, cand.modules, cand.chain_options);
    const WaypointModel model(chain, task);
    const DesignProblem problem(model);
    ProblemWorkspace pws(problem);
    WaypointWorkspace wws(model);
    kinematics::ChainWorkspace kws(chain);
    Eigen::Matrix<double, 3, Eigen::Dynamic> Aq(3, chain.numJoints()), Ad(3, chain.numDesign());
    const Eigen::VectorXd lo = chain.designLower(), hi = chain.designUpper();
    const int n = chain.numJoints(), m = chain.numDesign();
    std::mt19937_64 rng(options.rng_seed * 1000003ull + static_cast<std::uint64_t>(ci));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    ++summary.candidates_tried;
    prog.dof = cand.dof;
    prog.candidate = ci + 1;

    // F_i of every target for design d; fills the IK solutions.
    auto evaluate = [&](Individual& ind) {
      ind.q.assign(T, Eigen::VectorXd::Zero(n));
      ind.cost = 0.0;
      for (int i = 0; i < T; ++i) {
        const task::Target& t = task.targets[i];
        IkContext ctx{&chain, &t, &ind.d, &kws, &Aq, &Ad};
        double best = 1e300;
        for (int r = 0; r < ga.ik_restarts; ++r) {
          nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(n));
          opt.set_min_objective(ikObjective, &ctx);
          opt.set_maxeval(ga.ik_iterations);
          opt.set_ftol_abs(1e-14);
          std::vector<double> x(n), lb(n, -2 * M_PI), ub(n, 2 * M_PI);
          for (auto& v : x) v = -M_PI + 2 * M_PI * u(rng);
          opt.set_lower_bounds(lb);
          opt.set_upper_bounds(ub);
          double f = 0.0;
          try {
            opt.optimize(x, f);
          } catch (const std::exception&) {  // NLopt's roundoff stops keep the last x
            f = ikObjective(static_cast<unsigned>(n), x.data(), nullptr, &ctx);
          }
          if (f < best) best = f, ind.q[i] = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
        }
        // F_i = position error (+ angle error in position units) + collision term.
        model.evaluate(wws, ind.q[i], ind.d, &t, false);
        const auto& rows = wws.rows;
        const int tool = chain.toolFrame();
        double Fi = (wws.kin.p[tool] - t.position).norm();
        if (t.tip_axis)
          Fi += std::acos(std::clamp(wws.kin.R[tool].col(2).dot(*t.tip_axis), -1.0, 1.0)) /
                (t.tolerance.angle_deg * kDeg) * t.tolerance.position;
        bool collision = false;
        for (int r = model.numTargetRows(t); r < rows.count; ++r)
          collision = collision || rows.value[r] < rows.lower[r] || rows.value[r] > rows.upper[r];
        ind.cost += Fi + (collision ? 1e7 : 1e-7);
      }
      ++summary.seeds_started;
    };
    auto randomDesign = [&] {
      Individual ind;
      ind.d.resize(m);
      for (int i = 0; i < m; ++i) ind.d[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
      return ind;
    };

    bool solved = false;
    while (!solved && elapsed() < deadline && !(cancel && cancel->load())) {
      // One run: a random population, then generations.
      std::vector<Individual> pop;
      for (int p = 0; p < ga.population; ++p) pop.push_back(randomDesign()), evaluate(pop.back());
      for (int gen = 0;; ++gen) {
        std::sort(pop.begin(), pop.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; });
        prog.seeds_started = summary.seeds_started;
        prog.best_cost = pop.front().cost;
        prog.elapsed = elapsed();
        if (progress) progress(prog);
        const bool fit = 1.0 / pop.front().cost > 1.0 / (T * 0.001);
        if (fit || gen + 1 >= ga.generations || elapsed() >= deadline || (cancel && cancel->load())) break;
        pop.resize(ga.elite);
        while (static_cast<int>(pop.size()) < ga.population) {
          auto pick = [&]() -> const Individual& {  // tournament of two among the elite
            const auto& a = pop[static_cast<std::size_t>(u(rng) * ga.elite) % ga.elite];
            const auto& b = pop[static_cast<std::size_t>(u(rng) * ga.elite) % ga.elite];
            return a.cost < b.cost ? a : b;
          };
          const Individual& p1 = pick();
          const Individual& p2 = pick();
          Individual child;
          child.d.resize(m);
          for (int i = 0; i < m; ++i) {
            const double w = u(rng);
            child.d[i] = w * p1.d[i] + (1 - w) * p2.d[i] + ga.mutation * (hi[i] - lo[i]) * normal(rng);
            child.d[i] = std::clamp(child.d[i], lo[i], hi[i]);
          }
          evaluate(child);
          pop.push_back(std::move(child));
        }
      }
      // The check: the same rows as the main method at every target.
      const Individual& best = pop.front();
      const Eigen::VectorXd x = problem.pathThrough(best.d, best.q);
      Design design = makeDesign(cand, chain, problem, x, pws);
      if (static_cast<int>(design.reached.size()) == T) {
        ++summary.seeds_converged;
        summary.designs.assign(1, std::move(design));  // replaces any partial of a smaller candidate
        solved = true;
      } else if (summary.designs.empty() || design.reached.size() > summary.designs.front().reached.size()) {
        summary.designs.assign(1, std::move(design));  // best partial so far
      }
    }
    if (solved) break;
    if (elapsed() >= options.time_limit || (cancel && cancel->load())) break;
  }
  summary.time_s = elapsed();
  const bool solved = !summary.designs.empty() && static_cast<int>(summary.designs.front().reached.size()) == T;
  if (solved) {
    summary.status = SynthStatus::Solved;
  } else {
    summary.status = elapsed() >= options.time_limit ? SynthStatus::Timeout : SynthStatus::Infeasible;
    if (!summary.designs.empty() && summary.designs.front().reached.empty()) summary.designs.clear();
    if (!summary.designs.empty() && summary.status == SynthStatus::Infeasible) summary.status = SynthStatus::Partial;
  }
  summary.unreached = unreachedTargets(summary.designs, T);
  return summary;
}

}  // namespace modsynth::synth
