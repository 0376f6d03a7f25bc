#include "modsynth/synth/candidate_search.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <thread>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/synth/minima_tally.hpp"

namespace modsynth::synth {

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Partial: return "partial";
    case SearchStatus::Infeasible: return "infeasible";
    case SearchStatus::Stopped: return "stopped";
  }
  return "?";
}

bool SynthOptions::IsValid(std::string* why) const {
  if (seeds < 1) return *why = "seeds must be >= 1", false;
  if (threads < 0) return *why = "threads must be >= 0", false;
  if (max_rounds < 1) return *why = "max_rounds must be >= 1", false;
  if (!(give_up_chance >= 0.0 && give_up_chance <= 1.0)) return *why = "give_up_chance must be in [0, 1]", false;
  if (give_up_min_starts < 1) return *why = "give_up_min_starts must be >= 1", false;
  if (accept_attempts < 1) return *why = "accept_attempts must be >= 1", false;
  if (keep < 1) return *why = "keep must be >= 1", false;
  return nlp.IsValid(why);
}

namespace {

// "the housing of module 2 (X5-9)": what a segment fixed to the world belongs to.
std::string partName(const model::Chain& chain, int module) {
  if (module < 0 || module >= static_cast<int>(chain.modules.size())) return "the base";
  return "module " + std::to_string(module + 1) + " (" + chain.modules[module] + ")";
}

LevelEffort& levelOf(SearchSummary& s, int dof) {
  if (s.levels.empty() || s.levels.back().dof != dof) {
    s.levels.push_back({});
    s.levels.back().dof = dof;
  }
  return s.levels.back();
}

}  // namespace

SynthOptions optionsFromTask(const task::TaskSpec& task) {
  SynthOptions o;
  o.seeds = task.solver.seeds;
  o.rng_seed = task.solver.rng_seed;
  o.threads = task.solver.threads;
  o.keep = task.solver.keep;
  return o;
}

int resolveThreads(int requested) {
  return requested > 0 ? requested : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

SearchSummary searchCandidates(const task::TaskSpec& task, const scene::Scene& scene, const SynthOptions& options,
                               const SearchStrategy& strategy, const run::ProgressFn& progress,
                               const run::Termination& termination) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("SynthOptions: " + why);
  const double t0 = termination.elapsed();
  SearchSummary summary;
  const std::vector<Candidate> candidates = enumerateCandidates(task);
  const int rounds_per_candidate = strategy.roundsPerCandidate(options);
  double best_cost = std::numeric_limits<double>::infinity();
  std::optional<Design> best_partial;
  std::optional<Design> refused;  // the first design `accept` refused
  int judged = 0, refused_dof = 0;
  bool stopped = false, judging_done = false;
  run::Progress prog;
  prog.candidates = static_cast<int>(candidates.size());

  for (int ci = 0; ci < static_cast<int>(candidates.size()) && !stopped && !judging_done; ++ci) {
    const Candidate& cand = candidates[ci];
    // With `keep`, the rest of the fewest joints' candidates are searched too.
    if (!summary.designs.empty() && cand.dof != summary.designs.front().chain.numJoints()) break;
    const model::Chain chain = model::buildChain(task.catalog, cand.modules, cand.chain_options);
    const constraints::WaypointModel model(chain, task, scene);
    ++summary.candidates_tried;
    LevelEffort& level = levelOf(summary, cand.dof);
    const auto clashes = model.fixedClashes();
    if (!clashes.empty()) {  // a part fixed to the world sits in an obstacle: no row can fix it
      const auto& c = clashes.front();
      summary.skipped.push_back({cand.dof, cand.modules, cand.base_label, partName(chain, c.module), c.obstacle,
                                 c.shortfall});
      ++level.skipped;
      if (level.candidates == 0) level.outcome = "skipped";
      continue;
    }
    const DesignProblem problem(model);
    prog.dof = cand.dof;
    prog.candidate = ci + 1;
    auto report = [&](const char* stage) {
      prog.stage = stage;
      prog.best_cost = best_cost;
      prog.seeds_started = summary.seeds_started;
      prog.elapsed = termination.elapsed();
      if (progress) progress(prog);
    };
    const CandidateContext context{ci, cand, chain, model, problem, options, resolveThreads(options.threads), report};
    const auto search = strategy.begin(context);
    // The last candidate keeps starting rounds until it is solved, given up on
    // evidence, or the run is stopped.
    const bool last = ci + 1 == static_cast<int>(candidates.size());
    MinimaTally tally;
    int starts = 0;
    std::string outcome = "round budget spent";
    for (int round = 0; last || round < rounds_per_candidate; ++round) {
      if (termination.stop()) {
        stopped = true;
        outcome = "stopped";
        break;
      }
      RoundOutcome out = search->round(round, termination);
      summary.seeds_started += out.starts;
      summary.seeds_converged += out.converged;
      summary.seeding_s += out.seeding_s;
      summary.nlp_s += out.nlp_s;
      starts += out.starts;
      for (const double c : out.minima) tally.add(c);
      best_cost = std::min(best_cost, out.best_cost);
      if (out.solved && options.accept) {
        // Once a design is taken (keep > 1), refused ones only count as minima.
        const bool first = summary.designs.empty();
        judged += first;
        if (!options.accept(*out.solved)) {
          ++level.refused;
          tally.add(0.0);
          if (!refused && first) refused = std::move(out.solved), refused_dof = cand.dof;
          out.solved.reset();
          if (first && judged >= options.accept_attempts) {
            judging_done = true;
            outcome = "refused designs taken";
            break;
          }
        }
      }
      if (out.solved) {
        summary.designs.push_back(std::move(*out.solved));
        outcome = "solved";
        break;
      }
      if (out.partial && !out.partial->reached.empty() && (!best_partial || betterPartial(*out.partial, *best_partial)))
        best_partial = std::move(out.partial);
      report("seeding");
      if (tally.starts() >= options.give_up_min_starts && tally.newMinimumChance() <= options.give_up_chance) {
        outcome = "given up on evidence";
        break;
      }
    }
    ++level.candidates;
    level.starts += starts;
    level.minima += tally.minima();
    level.seen_once += tally.seenOnce();
    level.new_minimum_chance = level.candidates == 1 ? tally.newMinimumChance()
                                                     : std::max(level.new_minimum_chance, tally.newMinimumChance());
    // A level's outcome: solved if a candidate was; else what ended its last candidate.
    if (level.outcome != "solved") level.outcome = outcome;
    if (!summary.designs.empty() && options.keep == 1) break;
    stopped = stopped || termination.stop();
    if (stopped && level.outcome != "solved") level.outcome = "stopped";
  }

  summary.time_s = termination.elapsed() - t0;
  // The best `keep` by objective; among equals, the earlier candidate.
  std::stable_sort(summary.designs.begin(), summary.designs.end(),
                   [](const Design& a, const Design& b) { return a.objective < b.objective; });
  if (static_cast<int>(summary.designs.size()) > options.keep) summary.designs.resize(options.keep);
  // Nothing accepted: the first refused design still reaches every target.
  if (summary.designs.empty() && refused) {
    for (auto& l : summary.levels)
      if (l.dof == refused_dof) l.outcome = "solved";
    summary.designs.push_back(std::move(*refused));
  }
  if (!summary.designs.empty()) {
    summary.status = SearchStatus::Solved;
  } else {
    if (best_partial) summary.designs.push_back(std::move(*best_partial));
    summary.status = stopped ? SearchStatus::Stopped
                             : (summary.designs.empty() ? SearchStatus::Infeasible : SearchStatus::Partial);
  }
  summary.unreached = unreachedTargets(summary.designs, static_cast<int>(task.targets.size()));
  return summary;
}

}  // namespace modsynth::synth
