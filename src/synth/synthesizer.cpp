#include "modsynth/synth/synthesizer.hpp"

#include <chrono>
#include <cstdlib>
#include <optional>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "modsynth/synth/design_problem.hpp"
#include "modsynth/synth/target_seeder.hpp"

namespace modsynth::synth {

const char* to_string(SynthStatus status) {
  switch (status) {
    case SynthStatus::Solved: return "solved";
    case SynthStatus::Partial: return "partial";
    case SynthStatus::Infeasible: return "infeasible";
    case SynthStatus::Timeout: return "timeout";
  }
  return "?";
}

bool SynthOptions::IsValid(std::string* why) const {
  if (seeds < 1) return *why = "seeds must be >= 1", false;
  if (!(time_limit > 0.0)) return *why = "time limit must be > 0", false;
  if (threads < 0) return *why = "threads must be >= 0", false;
  if (max_rounds < 1) return *why = "max_rounds must be >= 1", false;
  return nlp.IsValid(why);
}

SynthOptions optionsFromTask(const task::TaskSpec& task) {
  SynthOptions o;
  o.seeds = task.solver.seeds;
  o.time_limit = task.solver.time_limit;
  o.rng_seed = task.solver.rng_seed;
  o.threads = task.solver.threads;
  return o;
}

namespace {

using Clock = std::chrono::steady_clock;

// SplitMix64: decorrelates (rng_seed, candidate, start) into one stream seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::vector<int> reachedTargets(const DesignProblem& p, const Eigen::VectorXd& x, ProblemWorkspace& ws) {
  // A target is reached when its own rows and every path row at it hold.
  std::vector<int> out;
  const auto& targets = p.model().task().targets;
  for (int i = 0; i < static_cast<int>(targets.size()); ++i) {
    const int k = p.targetWaypoint(i);
    p.model().evaluate(ws.wp, p.joints(x, k), p.design(x), &targets[i], false);
    if (ws.wp.rows.allHold(kRowSlack)) out.push_back(i);
  }
  return out;
}

}  // namespace

Design makeDesign(const Candidate& c, const model::Chain& chain, const DesignProblem& p, const Eigen::VectorXd& x,
                  ProblemWorkspace& ws) {
  Design d;
  d.candidate = c;
  d.chain = chain;
  d.d = p.design(x);
  for (int k = 0; k < p.numWaypoints(); ++k) d.waypoints.push_back(p.joints(x, k));
  for (std::size_t i = 0; i < p.model().task().targets.size(); ++i) d.target_waypoint.push_back(p.targetWaypoint(int(i)));
  d.reached = reachedTargets(p, x, ws);
  return d;
}

std::vector<int> unreachedTargets(const std::vector<Design>& designs, int targets) {
  std::vector<bool> hit(targets, false);
  for (const auto& d : designs)
    for (int i : d.reached) hit[i] = true;
  std::vector<int> out;
  for (int i = 0; i < targets; ++i)
    if (!hit[i]) out.push_back(i);
  return out;
}

SynthSummary synthesize(const task::TaskSpec& task, const SynthOptions& options, const ProgressFn& progress,
                        const std::atomic<bool>* cancel) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("SynthOptions: " + why);
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());

  NlpOptions nlp_base = options.nlp;
  nlp_base.constraint_tolerance = kRowSlack;
  if (const char* v = std::getenv("MODSYNTH_IPOPT_PRINT")) nlp_base.print_level = std::atoi(v);  // debugging aid

  SynthSummary summary;
  const std::vector<Candidate> candidates = enumerateCandidates(task);
  double best_cost = std::numeric_limits<double>::infinity();
  std::optional<Design> best_partial;
  bool out_of_time = false;
  Progress prog;
  prog.candidates = static_cast<int>(candidates.size());

  for (int ci = 0; ci < static_cast<int>(candidates.size()) && !out_of_time; ++ci) {
    const Candidate& cand = candidates[ci];
    // Budget: an equal share of the time left for every candidate left.
    const double share = (options.time_limit - elapsed()) / double(candidates.size() - ci);
    const double cand_deadline = elapsed() + share;
    const model::Chain chain = model::buildChain(task.catalog, cand.modules, cand.chain_options);
    const WaypointModel model(chain, task);
    ++summary.candidates_tried;
    if (model.constantViolations() > 0) continue;  // the base itself sits in an obstacle
    const DesignProblem problem(model);
    const TargetSeeder seeder(model);
    ProblemWorkspace pws(problem);
    std::vector<WaypointWorkspace> thread_ws;
    for (int t = 0; t < threads; ++t) thread_ws.emplace_back(model);
    prog.dof = cand.dof;
    prog.candidate = ci + 1;
    auto report = [&](const char* stage) {
      prog.stage = stage;
      prog.best_cost = best_cost;
      prog.elapsed = elapsed();
      if (progress) progress(prog);
    };

    const Eigen::VectorXd lo = chain.designLower(), hi = chain.designUpper();
    const int n = chain.numJoints(), T = static_cast<int>(task.targets.size());
    bool solved = false;
    // A candidate is given up after max_rounds only if another one follows it; the
    // last one keeps starting seeds until it is solved or the time limit is reached.
    const bool last = ci + 1 == static_cast<int>(candidates.size());
    for (int round = 0; (last || round < options.max_rounds) && !solved; ++round) {
      if (elapsed() > cand_deadline || (cancel && cancel->load())) break;
      const double round_start = elapsed();
      std::vector<SeedResult> starts(options.seeds);
      auto work = [&](int t) {
        for (int s = t; s < options.seeds; s += threads) {
          const std::uint64_t index = std::uint64_t(round) * options.seeds + s;
          std::mt19937_64 rng(mix(mix(mix(options.rng_seed) ^ std::uint64_t(ci)) ^ index));
          std::uniform_real_distribution<double> u(0.0, 1.0);
          Eigen::VectorXd d0(lo.size());
          for (int i = 0; i < lo.size(); ++i) d0[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
          std::vector<Eigen::VectorXd> q0(T, Eigen::VectorXd(n));
          for (auto& q : q0)
            for (int j = 0; j < n; ++j) q[j] = -M_PI + 2.0 * M_PI * u(rng);
          starts[s] = seeder.run(d0, q0, thread_ws[t]);
        }
      };
      if (threads == 1) {
        work(0);
      } else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
        for (auto& th : pool) th.join();
      }
      summary.seeding_s += elapsed() - round_start;
      summary.seeds_started += options.seeds;
      prog.seeds_started = summary.seeds_started;
      for (int s = 0; s < options.seeds && !solved; ++s) {
        const SeedResult& seed = starts[s];
        if (!seed.feasible) {
          if (seed.cost < best_cost) {
            best_cost = seed.cost;
            const Eigen::VectorXd x = problem.pathThrough(seed.d, seed.q);
            Design partial = makeDesign(cand, chain, problem, x, pws);
            if (!best_partial || partial.reached.size() > best_partial->reached.size()) best_partial = std::move(partial);
          }
          continue;
        }
        ++summary.seeds_converged;
        best_cost = 0.0;
        report("nlp");
        const Eigen::VectorXd x0 = problem.pathThrough(seed.d, seed.q);
        NlpOptions nlp = nlp_base;
        nlp.max_seconds = std::max(0.05, std::min(nlp.max_seconds, options.time_limit - elapsed()));
        const double nlp_start = elapsed();
        const NlpResult r = solveNlp(problem, x0, nlp);
        summary.nlp_s += elapsed() - nlp_start;
        const double viol_nlp = r.x.size() ? problem.maxViolation(r.x, pws) : 1e300;
        const double viol_x0 = problem.maxViolation(x0, pws);
        // The NLP's answer if it holds every row; else the seeded path if that does.
        const bool use_nlp = viol_nlp <= kRowSlack;
        if (!use_nlp && viol_x0 > kRowSlack) continue;
        Design design = makeDesign(cand, chain, problem, use_nlp ? r.x : x0, pws);
        design.nlp_status = r.status;
        design.ipopt_status = r.ipopt_status;
        design.optimized = use_nlp && r.ok();
        summary.designs.push_back(std::move(design));
        solved = true;
      }
      report("seeding");
    }
    if (solved) break;
    if (elapsed() >= options.time_limit || (cancel && cancel->load())) out_of_time = true;
  }

  summary.time_s = elapsed();
  if (!summary.designs.empty()) {
    summary.status = SynthStatus::Solved;
  } else {
    summary.status = out_of_time ? SynthStatus::Timeout : SynthStatus::Infeasible;
    if (best_partial && !best_partial->reached.empty()) {
      summary.designs.push_back(*best_partial);
      if (summary.status == SynthStatus::Infeasible) summary.status = SynthStatus::Partial;
    }
  }
  summary.unreached = unreachedTargets(summary.designs, static_cast<int>(task.targets.size()));
  if (summary.status == SynthStatus::Solved && !summary.unreached.empty()) summary.status = SynthStatus::Partial;
  return summary;
}

}  // namespace modsynth::synth
