#include "modsynth/synth/candidate_search.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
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

// One candidate's search while its level is searched: its chain and problem, its
// strategy's search and the evidence so far.
struct Contender {
  Contender(const Candidate& c, int i, const task::TaskSpec& task, const scene::Scene& scene)
      : candidate(c),
        index(i),
        chain(model::buildChain(task.catalog, c.modules, c.chain_options)),
        model(chain, task, scene),
        problem(model) {}
  const Candidate& candidate;
  const int index;  // in the candidate list: its random streams
  const model::Chain chain;
  const constraints::WaypointModel model;
  const DesignProblem problem;
  std::unique_ptr<CandidateSearch> search;
  std::function<void(const char*)> report;
  bool last = false;
  MinimaTally tally;
  int starts = 0;
  int rounds = 0;        // rounds it has had
  bool reached = false;  // its turn came: it counts in its level
  double best_cost = std::numeric_limits<double>::infinity();
  std::string outcome = "round budget spent";
  bool counted = false;
};

// The race within a level leaves the worse half behind after this many rounds, then
// after twice as many, and so on.
constexpr int kFirstCut = 4;

}  // namespace

SynthOptions optionsFromTask(const task::TaskSpec& task) {
  SynthOptions o;
  o.seeds = task.solver.seeds;
  o.rng_seed = task.solver.rng_seed;
  o.threads = task.solver.threads;
  o.keep = task.solver.keep;
  o.rank_later = task.solver.rank == task::SolverSettings::Rank::Effort;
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
  const int threads = resolveThreads(options.threads);
  double best_cost = std::numeric_limits<double>::infinity();
  std::optional<Design> best_partial;
  std::optional<Design> refused;  // the first design `accept` refused
  int judged = 0, refused_dof = 0;
  bool stopped = false, judging_done = false;
  run::Progress prog;
  prog.candidates = static_cast<int>(candidates.size());

  for (std::size_t first = 0; first < candidates.size() && !stopped && !judging_done;) {
    // One level: the candidates with the same number of joints.
    const int dof = candidates[first].dof;
    std::size_t end = first;
    while (end < candidates.size() && candidates[end].dof == dof) ++end;
    LevelEffort& level = levelOf(summary, dof);
    std::vector<std::unique_ptr<Contender>> field;
    for (std::size_t ci = first; ci < end; ++ci) {
      auto c = std::make_unique<Contender>(candidates[ci], static_cast<int>(ci), task, scene);
      const auto clashes = c->model.fixedClashes();
      if (!clashes.empty()) {  // a part fixed to the world sits in an obstacle: no row can fix it
        ++summary.candidates_tried;
        const auto& k = clashes.front();
        summary.skipped.push_back({dof, c->candidate.modules, c->candidate.base_label, partName(c->chain, k.module),
                                   k.obstacle, k.shortfall});
        ++level.skipped;
        if (level.candidates == 0) level.outcome = "skipped";
        continue;
      }
      Contender& me = *c;
      auto report = [&, index = c->index](const char* stage) {
        prog.dof = dof;
        prog.candidate = index + 1;
        prog.stage = stage;
        prog.best_cost = best_cost;
        prog.seeds_started = summary.seeds_started;
        prog.elapsed = termination.elapsed();
        if (progress) progress(prog);
      };
      me.search = strategy.begin({me.index, me.candidate, me.chain, me.model, me.problem, options, threads, report});
      me.report = report;
      // The last candidate keeps starting rounds until it is solved, given up on
      // evidence, or the run is stopped.
      me.last = ci + 1 == candidates.size();
      field.push_back(std::move(c));
    }
    // A contender that ran is counted in its level once it ends (or the level does).
    auto count = [&](Contender& c) {
      if (c.counted || !c.reached) return;
      c.counted = true;
      ++level.candidates;
      level.starts += c.starts;
      level.minima += c.tally.minima();
      level.seen_once += c.tally.seenOnce();
      level.new_minimum_chance = level.candidates == 1 ? c.tally.newMinimumChance()
                                                       : std::max(level.new_minimum_chance, c.tally.newMinimumChance());
      // A level's outcome: solved if a candidate was; else what ended its last candidate.
      if (level.outcome != "solved") level.outcome = c.outcome;
    };
    // One round of contender c; false when it is done.
    auto step = [&](Contender& c) {
      summary.candidates_tried += !c.reached;
      c.reached = true;
      const int round = c.rounds++;
      if (!c.last && round >= rounds_per_candidate) return false;  // outcome: round budget spent
      if (termination.stop()) {
        stopped = true;
        c.outcome = "stopped";
        return false;
      }
      RoundOutcome out = c.search->round(round, termination);
      summary.seeds_started += out.starts;
      summary.seeds_converged += out.converged;
      summary.seeding_s += out.seeding_s;
      summary.nlp_s += out.nlp_s;
      summary.nlp_solves += out.nlp_solves;
      summary.nlp_iterations += out.nlp_iterations;
      c.starts += out.starts;
      for (const double m : out.minima) c.tally.add(m);
      best_cost = std::min(best_cost, out.best_cost);
      c.best_cost = std::min(c.best_cost, out.best_cost);
      if (out.solved && options.accept) {
        // Once a design is taken (every candidate searched), refused ones only count as minima.
        const bool first_design = summary.designs.empty();
        judged += first_design;
        if (!options.accept(*out.solved)) {
          ++level.refused;
          c.tally.add(0.0);
          if (!refused && first_design) refused = std::move(out.solved), refused_dof = dof;
          out.solved.reset();
          if (first_design && judged >= options.accept_attempts) {
            judging_done = true;
            c.outcome = "refused designs taken";
            return false;
          }
        }
      }
      if (out.solved) {
        summary.designs.push_back(std::move(*out.solved));
        c.outcome = "solved";
        return false;
      }
      if (out.partial && !out.partial->reached.empty() && (!best_partial || betterPartial(*out.partial, *best_partial)))
        best_partial = std::move(out.partial);
      c.report("seeding");
      if (c.tally.starts() >= options.give_up_min_starts && c.tally.newMinimumChance() <= options.give_up_chance) {
        c.outcome = "given up on evidence";
        return false;
      }
      return true;
    };
    // The candidates take their rounds in turn, and the worse half by best residual is
    // left behind after rounds 4, 8, 16, ...: a level that fails costs a few rounds of
    // each candidate, not the evidence of every one. With one design to find (keep 1)
    // the level ends at its first design; when every candidate's is wanted, the first
    // design ends the race and those left behind go on from their next round.
    std::vector<Contender*> active, behind;
    for (auto& c : field) active.push_back(c.get());
    const std::size_t designs_before = summary.designs.size();
    auto level_over = [&] { return stopped || judging_done || (!summary.designs.empty() && !options.everyCandidate()); };
    auto byIndex = [](const Contender* a, const Contender* b) { return a->index < b->index; };
    bool race = active.size() > 1;
    for (int round = 0; !active.empty() && !level_over(); ++round) {
      std::vector<Contender*> going;
      for (Contender* c : active) {
        if (level_over()) break;
        if (step(*c))
          going.push_back(c);
        else
          count(*c);
      }
      if (level_over()) break;
      active = going;
      if (race && summary.designs.size() > designs_before) {
        race = false;
        for (Contender* c : behind) c->outcome = "round budget spent";
        active.insert(active.end(), behind.begin(), behind.end());
        behind.clear();
        std::sort(active.begin(), active.end(), byIndex);
      }
      if (race && active.size() > 1 && round + 1 >= kFirstCut && ((round + 1) & round) == 0) {
        std::stable_sort(active.begin(), active.end(),
                         [](const Contender* a, const Contender* b) { return a->best_cost < b->best_cost; });
        for (std::size_t i = (active.size() + 1) / 2; i < active.size(); ++i) {
          active[i]->outcome = "left behind";
          behind.push_back(active[i]);
          if (!options.everyCandidate()) count(*active[i]);  // never called back
        }
        active.resize((active.size() + 1) / 2);
        std::sort(active.begin(), active.end(), byIndex);
      }
    }
    for (auto& c : field) count(*c);
    stopped = stopped || termination.stop();
    if (stopped && level.outcome != "solved") level.outcome = "stopped";
    if (!summary.designs.empty()) break;
    first = end;
  }

  summary.time_s = termination.elapsed() - t0;
  // The best `keep` by objective; among equals, the earlier candidate.
  std::stable_sort(summary.designs.begin(), summary.designs.end(),
                   [](const Design& a, const Design& b) { return a.objective < b.objective; });
  if (!options.rank_later && static_cast<int>(summary.designs.size()) > options.keep)
    summary.designs.resize(options.keep);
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
