#include "modsynth/synth/multistart_search.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/math/random_streams.hpp"
#include "modsynth/model/joint_range.hpp"
#include "modsynth/synth/candidate_search.hpp"
#include "parallel.hpp"

namespace modsynth::synth {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class Multistart : public CandidateSearch {
 public:
  Multistart(const CandidateContext& c, SeedOptions seeding)
      : c_(c), seeder_(c.model, seeding), pws_(c.problem), lo_(c.chain.designLower()), hi_(c.chain.designUpper()) {
    for (int t = 0; t < c.threads; ++t) thread_ws_.emplace_back(c.model);
    seed_fits_ = seedFits();
  }

  RoundOutcome round(int round, const run::Termination& termination) override {
    const SynthOptions& o = c_.options;
    const int T = static_cast<int>(c_.model.task().targets.size());
    RoundOutcome out;
    const auto t0 = std::chrono::steady_clock::now();
    // With a seed, round 0 is the seed alone (when it solves, drawn starts would be
    // wasted) and the drawn rounds after it are the unseeded search's rounds 0, 1, ...:
    // a seed that fails costs one start and changes nothing else.
    const bool seeded = round == 0 && seed_fits_;
    const int drawn_round = seed_fits_ ? round - 1 : round;
    const int count = seeded ? 1 : o.seeds;
    std::vector<SeedResult> starts(count);
    std::vector<char> ran(count, 0);  // a stopped run skips the starts it did not reach
    runParallel(c_.threads, count, [&](int worker, int s) {
      if (termination.stop()) return;
      ran[s] = 1;
      const std::uint64_t index = std::uint64_t(std::max(drawn_round, 0)) * std::uint64_t(o.seeds) + std::uint64_t(s);
      std::mt19937_64 rng(math::streamSeed(o.rng_seed, std::uint64_t(c_.index), index));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      Eigen::VectorXd d0(lo_.size());
      for (int i = 0; i < lo_.size(); ++i) d0[i] = lo_[i] + u(rng) * (hi_[i] - lo_[i]);
      // One drawn configuration for every target of a start: its targets then tend to
      // end on one branch of the inverse kinematics, not a wrist flip between two
      // neighbouring targets that the NLP must undo (hebi-square-4's tool path).
      std::vector<Eigen::VectorXd> q0(T, drawConfiguration(rng));
      if (drawn_round >= kNearestFromRound) nearestDraws(d0, rng, thread_ws_[worker].kin, q0);
      if (seeded && s == 0) d0 = o.seed->d.cwiseMax(lo_).cwiseMin(hi_), q0 = o.seed->q;
      starts[s] = seeder_.run(d0, q0, thread_ws_[worker], termination);
    });
    out.seeding_s = secondsSince(t0);
    out.starts = static_cast<int>(std::count(ran.begin(), ran.end(), 1));
    out.best_cost = std::numeric_limits<double>::infinity();
    for (int s = 0; s < count && !out.solved; ++s) {
      if (!ran[s]) continue;
      if (termination.stop()) break;
      const SeedResult& seed = starts[s];
      out.best_cost = std::min(out.best_cost, seed.feasible ? 0.0 : seed.cost);
      Eigen::VectorXd x0 = c_.problem.pathThrough(seed.d, seed.q);
      // A warm start's path moved with its targets, unless only the straight one holds.
      if (seeded && s == 0) {
        Eigen::VectorXd moved = seededPath(seed);
        if (seed.feasible && !holds(moved) && holds(x0)) moved = x0;
        x0 = std::move(moved);
      }
      if (!seed.feasible) {
        out.minima.push_back(seed.cost);
        offerPartial(out, x0, seed.cost);
        continue;
      }
      ++out.converged;
      if (c_.screen) break;  // a start that reaches every target is all a screen looks for
      // A warm start's path (an earlier solution moved with its targets) that holds
      // every row is kept as it is: polishing it costs as much as a cold solve.
      if (seeded && s == 0 && !o.seed->waypoints.empty() && holds(x0)) {
        Design design = makeDesign(c_.candidate, c_.chain, c_.problem, x0, pws_);
        design.nlp_status = NlpStatus::Kept;
        design.from_seed = true;
        out.solved = std::move(design);
        break;
      }
      if (c_.report) c_.report("nlp");
      const auto t_nlp = std::chrono::steady_clock::now();
      const NlpResult r = solveNear(x0, termination, out);
      const double nlp_s = secondsSince(t_nlp);
      out.nlp_s += nlp_s;
      out.nlp_longest_s = std::max(out.nlp_longest_s, nlp_s);
      // The NLP's answer if it holds every row; else the best point of the NLP that
      // does; else the seeded path if that does.
      const bool use_nlp = holds(r.x);
      const Eigen::VectorXd* x = use_nlp ? &r.x : holds(r.best_feasible) ? &r.best_feasible : holds(x0) ? &x0 : nullptr;
      // No path holds, but every target does: the design is taken and the planner
      // connects its targets (the NLP's waypoints are then only where it starts).
      const bool path_holds = x != nullptr;
      auto targetsHold = [&](const Eigen::VectorXd& y) {
        return y.size() > 0 && static_cast<int>(reachedTargets(c_.problem, y, pws_).size()) == T;
      };
      if (!path_holds) x = targetsHold(r.x) ? &r.x : targetsHold(x0) ? &x0 : nullptr;
      if (x == nullptr) continue;
      Design design = makeDesign(c_.candidate, c_.chain, c_.problem, *x, pws_);
      design.path_holds = path_holds;
      design.nlp_status = r.status;
      design.ipopt_status = r.ipopt_status;
      design.optimized = use_nlp && r.ok();
      design.from_seed = seeded && s == 0;
      out.solved = std::move(design);
    }
    return out;
  }

 private:
  // Whether every row of `problem` holds at x, within Ipopt's tolerance (pws_ serves the
  // candidate's problem and each of its reductions, nearRows). Without one: the full problem.
  bool holds(const Eigen::VectorXd& x, const DesignProblem& problem) {
    return x.size() > 0 && problem.maxViolation(x, pws_) <= constraints::kRowSlack;
  }
  bool holds(const Eigen::VectorXd& x) { return holds(x, c_.problem); }

  // Ipopt on the rows near their bounds at x0 (most clearance rows are far from theirs,
  // and Ipopt's cost grows with the rows); when its answer holds those but breaks a row
  // left out, again from there with the rows near it too. The full problem judges.
  // Counts each Ipopt run and its iterations in `out`.
  NlpResult solveNear(const Eigen::VectorXd& x0, const run::Termination& termination, RoundOutcome& out) {
    auto reduced = std::make_unique<DesignProblem>(c_.problem.nearRows(x0, kNearRow));
    // The progress line goes on through a long solve.
    const std::function<void()> report = c_.report ? std::function<void()>([this] { c_.report("nlp"); })
                                                   : std::function<void()>();
    NlpOptions cold = c_.options.nlp;
    cold.threads = c_.threads;
    NlpResult r = solveNlp(*reduced, x0, cold, termination, report);
    auto count = [&] {
      ++out.nlp_solves;
      out.nlp_iterations += r.iterations;
    };
    count();
    Eigen::VectorXd feasible = holds(r.best_feasible) ? r.best_feasible : Eigen::VectorXd();
    // Again only when the smaller problem was solved and a row left out broke: more
    // rows do not help an NLP that could not hold the rows it had.
    auto again = [&] { return holds(r.x, *reduced) && !holds(r.x); };
    // Each solve after the first starts from the last one's answer, which holds the rows
    // it had: a warm start keeps it there (the rover task: 3 cold solves whose answers
    // each broke a row left out, then the planner; warm, the second answer holds).
    NlpOptions warm = cold;
    warm.warm = true;
    for (int round = 1; round < kNearRounds && again() && !termination.stop(); ++round) {
      reduced = std::make_unique<DesignProblem>(c_.problem.nearRows(r.x, kNearRow, reduced.get()));
      r = solveNlp(*reduced, r.x, warm, termination, report);
      count();
      if (feasible.size() == 0 && holds(r.best_feasible)) feasible = r.best_feasible;
    }
    if (!holds(r.best_feasible)) r.best_feasible = feasible;
    return r;
  }
  static constexpr double kNearRow = 0.05;  // m of slack: rows farther from their bound are left out
  static constexpr int kNearRounds = 3;

  // Keeps the start's path as the round's partial answer when it beats the last one.
  void offerPartial(RoundOutcome& out, const Eigen::VectorXd& x, double cost) {
    std::vector<int> reached = reachedTargets(c_.problem, x, pws_);
    if (reached.empty()) return;
    if (out.partial && (reached.size() < out.partial->reached.size() ||
                        (reached.size() == out.partial->reached.size() && cost >= out.partial->cost)))
      return;
    out.partial = makeDesign(c_.candidate, c_.chain, c_.problem, x, pws_);
    out.partial->cost = cost;
  }

  // The seed's own waypoints, each moved by the blend of what the seeding stage moved
  // the targets on either side by; the straight path when it has none.
  Eigen::VectorXd seededPath(const SeedResult& lm) const {
    const SeedStart& seed = *c_.options.seed;
    const DesignProblem& p = c_.problem;
    if (static_cast<int>(seed.waypoints.size()) != p.numWaypoints()) return p.pathThrough(lm.d, lm.q);
    const int n = c_.chain.numJoints(), T = static_cast<int>(lm.q.size());
    Eigen::VectorXd x(p.numVariables());
    x.head(lm.d.size()) = lm.d;
    for (int k = 0; k < p.numWaypoints(); ++k) {
      int i = 0;
      while (i + 1 < T && p.targetWaypoint(i + 1) <= k) ++i;
      const int k0 = p.targetWaypoint(i);
      const double s = i + 1 < T ? double(k - k0) / double(p.targetWaypoint(i + 1) - k0) : 0.0;
      Eigen::VectorXd v = seed.waypoints[k] + (1.0 - s) * (lm.q[i] - seed.q[i]);
      if (s > 0.0) v += s * (lm.q[i + 1] - seed.q[i + 1]);
      x.segment(lm.d.size() + k * n, n) = v;
    }
    return x;
  }

  // Joint angles drawn within each joint's range.
  Eigen::VectorXd drawConfiguration(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Eigen::VectorXd q(c_.chain.numJoints());
    for (int j = 0; j < q.size(); ++j) {
      const model::Range r = model::drawRange(c_.chain.joints[j].limits());
      q[j] = r.min + (r.max - r.min) * u(rng);
    }
    return q;
  }

  // From a candidate's second drawn round on (drawn_round 1; a seed's own round is not
  // drawn): each target that asks for a position alone starts from whichever of the
  // start's shared draw (q0) and kNearestDraws - 1 more puts the tool nearest it with
  // design d, so starts reach targets a single draw leaves across the workspace
  // (gen-2dof-9pt-s923: its 2-joint design at 38 of rng seeds 1-40 instead of 25).
  // Targets with a tip axis or an orientation keep the shared draw: picking them by
  // position found HEBI designs less often (bench/README.md, "Why s923").
  void nearestDraws(const Eigen::VectorXd& d, std::mt19937_64& rng, kinematics::ChainWorkspace& kin,
                    std::vector<Eigen::VectorXd>& q0) const {
    const auto& targets = c_.model.task().targets;
    const auto positionOnly = [](const task::Target& t) { return !t.tip_axis && !t.rpy_deg; };
    if (std::none_of(targets.begin(), targets.end(), positionOnly)) return;
    std::vector<Eigen::VectorXd> draws{q0.front()};
    std::vector<Eigen::Vector3d> tools;
    for (int i = 0; i < kNearestDraws; ++i) {
      if (i > 0) draws.push_back(drawConfiguration(rng));
      kinematics::forwardKinematics(c_.chain, kin, draws[i], d);
      tools.push_back(kin.p[c_.chain.toolFrame()]);
    }
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (!positionOnly(targets[t])) continue;
      int nearest = 0;
      for (int i = 1; i < kNearestDraws; ++i)
        if ((tools[i] - targets[t].position).squaredNorm() < (tools[nearest] - targets[t].position).squaredNorm())
          nearest = i;
      q0[t] = draws[nearest];
    }
  }

  static constexpr int kNearestFromRound = 1;
  static constexpr int kNearestDraws = 8;

  // Whether the options' seed is for this candidate and has its dimensions.
  bool seedFits() const {
    const auto& seed = c_.options.seed;
    if (!seed || seed->modules != c_.candidate.modules || seed->base_label != c_.candidate.base_label) return false;
    if (seed->d.size() != lo_.size() || seed->q.size() != c_.model.task().targets.size()) return false;
    const auto fits = [&](const auto& q) { return q.size() == c_.chain.numJoints(); };
    return std::all_of(seed->q.begin(), seed->q.end(), fits) && std::all_of(seed->waypoints.begin(), seed->waypoints.end(), fits);
  }

  const CandidateContext c_;
  TargetSeeder seeder_;
  ProblemWorkspace pws_;
  Eigen::VectorXd lo_, hi_;
  std::vector<constraints::WaypointWorkspace> thread_ws_;
  bool seed_fits_ = false;  // the options' seed is this candidate's (seedFits)
};

}  // namespace

int MultistartSearch::roundsPerCandidate(const SynthOptions& options) const { return options.max_rounds; }

std::unique_ptr<CandidateSearch> MultistartSearch::begin(const CandidateContext& context) const {
  return std::make_unique<Multistart>(context, seeding_);
}

}  // namespace modsynth::synth
