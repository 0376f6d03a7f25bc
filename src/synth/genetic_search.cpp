#include "modsynth/synth/genetic_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <nlopt.hpp>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/kinematics/jacobians.hpp"
#include "modsynth/math/random_streams.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/model/joint_range.hpp"
#include "modsynth/synth/candidate_search.hpp"

namespace modsynth::synth {

bool GaOptions::IsValid(std::string* why) const {
  if (population < 2 || elite < 1 || elite > population) return *why = "need 1 <= elite <= population, population >= 2", false;
  if (generations < 1 || ik_restarts < 1 || ik_iterations < 1) return *why = "generations, restarts, iterations >= 1", false;
  if (!(mutation >= 0.0)) return *why = "mutation must be >= 0", false;
  if (runs_per_candidate < 1) return *why = "runs_per_candidate must be >= 1", false;
  return true;
}

namespace {

constexpr double kDeg = math::kDegToRad;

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

class GeneticRuns : public CandidateSearch {
 public:
  GeneticRuns(const CandidateContext& c, const GaOptions& ga)
      : c_(c),
        ga_(ga),
        pws_(c.problem),
        wws_(c.model),
        kws_(c.chain),
        Aq_(3, c.chain.numJoints()),
        Ad_(3, c.chain.numDesign()),
        lo_(c.chain.designLower()),
        hi_(c.chain.designUpper()) {}

  RoundOutcome round(int run, const run::Termination& termination) override {
    const auto t0 = std::chrono::steady_clock::now();
    const SynthOptions& o = c_.options;
    const int T = static_cast<int>(c_.model.task().targets.size()), m = c_.chain.numDesign();
    std::mt19937_64 rng(math::streamSeed(o.rng_seed, std::uint64_t(c_.index), math::kGaStream + std::uint64_t(run)));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    RoundOutcome out;
    auto randomDesign = [&] {
      Individual ind;
      ind.d.resize(m);
      for (int i = 0; i < m; ++i) ind.d[i] = lo_[i] + u(rng) * (hi_[i] - lo_[i]);
      return ind;
    };
    // One run: a random population, then generations.
    std::vector<Individual> pop;
    for (int p = 0; p < ga_.population && !termination.stop(); ++p) {
      pop.push_back(randomDesign());
      evaluate(pop.back(), rng);
      ++out.starts;
    }
    if (pop.empty()) return out;
    for (int gen = 0;; ++gen) {
      std::sort(pop.begin(), pop.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; });
      if (c_.report) c_.report("ga");
      const bool fit = 1.0 / pop.front().cost > 1.0 / (T * 0.001);
      if (fit || gen + 1 >= ga_.generations || termination.stop()) break;
      const int elite = std::min<int>(ga_.elite, static_cast<int>(pop.size()));
      pop.resize(elite);
      while (static_cast<int>(pop.size()) < ga_.population && !termination.stop()) {
        auto pick = [&]() -> const Individual& {  // tournament of two among the elite
          const auto& a = pop[static_cast<std::size_t>(u(rng) * elite) % elite];
          const auto& b = pop[static_cast<std::size_t>(u(rng) * elite) % elite];
          return a.cost < b.cost ? a : b;
        };
        const Individual& p1 = pick();
        const Individual& p2 = pick();
        Individual child;
        child.d.resize(m);
        for (int i = 0; i < m; ++i) {
          const double w = u(rng);
          child.d[i] = w * p1.d[i] + (1 - w) * p2.d[i] + ga_.mutation * (hi_[i] - lo_[i]) * normal(rng);
          child.d[i] = std::clamp(child.d[i], lo_[i], hi_[i]);
        }
        evaluate(child, rng);
        ++out.starts;
        pop.push_back(std::move(child));
      }
    }
    // The check: the same rows as the main method at every target.
    const Individual& best = *std::min_element(pop.begin(), pop.end(),
                                               [](const auto& a, const auto& b) { return a.cost < b.cost; });
    out.best_cost = best.cost;
    Design design = makeDesign(c_.candidate, c_.chain, c_.problem, c_.problem.pathThrough(best.d, best.q), pws_);
    design.cost = best.cost;
    if (static_cast<int>(design.reached.size()) == T) {
      ++out.converged;
      out.solved = std::move(design);
    } else {
      out.partial = std::move(design);
    }
    out.seeding_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

 private:
  // F_i of every target for design d; fills the IK solutions.
  void evaluate(Individual& ind, std::mt19937_64& rng) {
    const auto& task = c_.model.task();
    const int n = c_.chain.numJoints(), T = static_cast<int>(task.targets.size());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ind.q.assign(T, Eigen::VectorXd::Zero(n));
    ind.cost = 0.0;
    for (int i = 0; i < T; ++i) {
      const task::Target& t = task.targets[i];
      IkContext ctx{&c_.chain, &t, &ind.d, &kws_, &Aq_, &Ad_};
      double best = 1e300;
      for (int r = 0; r < ga_.ik_restarts; ++r) {
        nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(n));
        opt.set_min_objective(ikObjective, &ctx);
        opt.set_maxeval(ga_.ik_iterations);
        opt.set_ftol_abs(1e-14);
        std::vector<double> x(n), lb(n), ub(n);
        for (int j = 0; j < n; ++j) {
          const model::Range bounds = model::searchRange(c_.chain.joints[j].limits());
          const model::Range draw = model::drawRange(c_.chain.joints[j].limits());
          lb[j] = bounds.min, ub[j] = bounds.max;
          x[j] = draw.min + (draw.max - draw.min) * u(rng);
        }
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
      c_.model.evaluate(wws_, ind.q[i], ind.d, &t, false);
      const auto& rows = wws_.rows;
      const int tool = c_.chain.toolFrame();
      double Fi = (wws_.kin.p[tool] - t.position).norm();
      if (t.tip_axis)
        Fi += std::acos(std::clamp(wws_.kin.R[tool].col(2).dot(*t.tip_axis), -1.0, 1.0)) /
              (t.tolerance.angle_deg * kDeg) * t.tolerance.position;
      bool collision = false;
      for (int r = c_.model.numTargetRows(t); r < rows.count; ++r)
        collision = collision || rows.value[r] < rows.lower[r] || rows.value[r] > rows.upper[r];
      ind.cost += Fi + (collision ? 1e7 : 1e-7);
    }
  }

  const CandidateContext c_;
  GaOptions ga_;
  ProblemWorkspace pws_;
  constraints::WaypointWorkspace wws_;
  kinematics::ChainWorkspace kws_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Aq_, Ad_;
  Eigen::VectorXd lo_, hi_;
};

}  // namespace

GeneticSearch::GeneticSearch(GaOptions options) : ga_(options) {
  std::string why;
  if (!ga_.IsValid(&why)) throw std::invalid_argument("GaOptions: " + why);
}

int GeneticSearch::roundsPerCandidate(const SynthOptions&) const { return ga_.runs_per_candidate; }

std::unique_ptr<CandidateSearch> GeneticSearch::begin(const CandidateContext& context) const {
  return std::make_unique<GeneticRuns>(context, ga_);
}

}  // namespace modsynth::synth
