#include "modsynth/synth/candidate_search.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "modsynth/math/random_streams.hpp"
#include "modsynth/model/chain_builder.hpp"
#include "modsynth/synth/assembly_space.hpp"
#include "modsynth/synth/kinematic_twins.hpp"
#include "modsynth/synth/minima_tally.hpp"
#include "modsynth/synth/round_record.hpp"
#include "parallel.hpp"
#include "round_farm.hpp"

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
  if (shard && !(shard->count >= 1 && shard->index >= 0 && shard->index < shard->count))
    return *why = "shard must be I/N with 0 <= I < N", false;
  if (shard && !store) return *why = "a shard needs a store for its rounds", false;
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

// A screen's random streams, apart from every candidate's (a candidate's index is its
// place in the candidate list, far below this).
constexpr int kScreenStreams = 1 << 30;

// The chain of candidate c; a screen's without the limits its class does not share.
model::Chain contenderChain(const task::TaskSpec& task, const Candidate& c, bool screen) {
  model::Chain chain = model::buildChain(task.catalog, c.modules, c.chain_options);
  if (screen) dropTorqueAndLoadLimits(chain);
  return chain;
}

// One candidate's search while its level is searched: its chain and problem, its
// strategy's search and the evidence so far. A screen searches a kinematic class for a
// start that reaches every target (kinematic_twins.hpp) on its first member's chain
// without torque and load limits; its members are searched once it finds one.
struct Contender {
  Contender(const Candidate& c, int i, const task::TaskSpec& task, const scene::Scene& scene, bool is_screen = false)
      : candidate(c),
        order(i),
        index(is_screen ? kScreenStreams + i : i),
        screen(is_screen),
        chain(contenderChain(task, c, is_screen)),
        model(chain, task, scene),
        problem(model) {}
  const Candidate& candidate;
  const int order;  // in the candidate list (a screen: its first member's place)
  const int index;  // its random streams
  const bool screen;
  std::vector<int> members;  // a screen: its class, as indices into the level's list
  bool passed = false;       // a screen: a start reached every target
  bool ended = false;        // its own step ended it (not the level's end)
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
  bool done = false;  // the genetic search: its last round ended it
};

// The race within a level leaves the worse half behind after this many rounds, then
// after twice as many, and so on.
constexpr int kFirstCut = 4;

using StepFn = std::function<bool(Contender&)>;
using CountFn = std::function<void(Contender&)>;
using OverFn = std::function<bool()>;
using JoinFn = std::function<std::vector<Contender*>(Contender&)>;
using AheadFn = std::function<void(const std::vector<Contender*>&, bool now)>;

// The candidates take their rounds in turn, and the worse half by best residual is
// left behind after rounds 4, 8, 16, ...: a level that fails costs a few rounds of
// each candidate, not the evidence of every one. With one design to find (keep 1)
// the level ends at its first design; when every candidate's is wanted, the first
// design ends the race and those left behind go on from their next round. A screen
// that ends is followed at once by the contenders `joined` gives (its class's members
// when it reached every target), which then race like the others.
void race(std::vector<Contender*> active, const StepFn& step, const CountFn& count, const OverFn& level_over,
          const OverFn& found, const JoinFn& joined, bool every_candidate, const AheadFn& ahead) {
  std::vector<Contender*> behind;
  auto byPlace = [](const Contender* a, const Contender* b) {
    return a->order != b->order ? a->order < b->order : a->screen > b->screen;
  };
  bool racing = true;  // until the first design, when every candidate's is wanted
  for (int round = 0; !active.empty() && !level_over(); ++round) {
    std::vector<Contender*> going;
    ahead(active, false);
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (level_over()) break;
      Contender* c = active[i];
      if (step(*c)) {
        going.push_back(c);
      } else {
        count(*c);
        const std::vector<Contender*> members = joined(*c);
        ahead(members, true);
        active.insert(active.begin() + static_cast<std::ptrdiff_t>(i) + 1, members.begin(), members.end());
      }
    }
    if (level_over()) break;
    active = going;
    if (racing && found()) {
      racing = false;
      for (Contender* c : behind) c->outcome = "round budget spent";
      active.insert(active.end(), behind.begin(), behind.end());
      behind.clear();
      std::sort(active.begin(), active.end(), byPlace);
    }
    if (racing && active.size() > 1 && round + 1 >= kFirstCut && ((round + 1) & round) == 0) {
      std::stable_sort(active.begin(), active.end(),
                       [](const Contender* a, const Contender* b) { return a->best_cost < b->best_cost; });
      for (std::size_t i = (active.size() + 1) / 2; i < active.size(); ++i) {
        active[i]->outcome = "left behind";
        behind.push_back(active[i]);
        if (!every_candidate) count(*active[i]);  // never called back
      }
      active.resize((active.size() + 1) / 2);
      std::sort(active.begin(), active.end(), byPlace);
    }
  }
}

// The genetic search over sub-assemblies, for a level with too many candidates to race:
// a population of drawn candidates, one round each per generation; the best that are
// still going stay (and get their next round), the rest are children of two parents
// picked by tournament on their best residual, cut between sub-assemblies, mutated.
// Drawing a genome again gives its candidate its next round. Serial in the genomes
// (each round's starts run in parallel), so the run is the same on any machine load.
constexpr int kPopulation = 16;
constexpr int kElites = 4;
constexpr int kGenerations = 96;
constexpr int kDrawsPerMember = 50;  // draws before a generation is left smaller
constexpr std::uint64_t kGeneticStream = std::uint64_t(1) << 62;  // apart from the candidates' streams

void searchByGenes(const AssemblySpace& space, std::deque<Candidate>& drawn,
                   const std::function<Contender*(const Candidate&, bool)>& enter, const StepFn& step,
                   const CountFn& count, const OverFn& level_over, std::uint64_t rng_seed, int dof,
                   const std::function<void(const std::vector<Contender*>&)>& generation) {
  std::mt19937_64 rng(math::streamSeed(rng_seed, kGeneticStream, static_cast<std::uint64_t>(dof)));
  std::map<AssemblyGenome, Contender*> seen;  // null: no candidate, or one skipped
  auto member = [&](const AssemblyGenome& g) -> Contender* {
    const auto it = seen.find(g);
    if (it != seen.end()) return it->second;
    Contender* c = nullptr;
    if (auto candidate = space.candidate(g)) {
      drawn.push_back(std::move(*candidate));
      c = enter(drawn.back(), false);
    }
    seen.emplace(g, c);
    return c;
  };
  std::vector<Contender*> population;
  std::map<const Contender*, AssemblyGenome> genome;
  auto byCost = [](const Contender* a, const Contender* b) {
    return a->best_cost != b->best_cost ? a->best_cost < b->best_cost : a->index < b->index;
  };
  for (int gen = 0; gen < kGenerations && !level_over(); ++gen) {
    std::vector<Contender*> next;
    auto add = [&](const AssemblyGenome& g) {
      Contender* c = member(g);
      if (!c || c->done || std::find(next.begin(), next.end(), c) != next.end()) return;
      genome.emplace(c, g);
      next.push_back(c);
    };
    std::sort(population.begin(), population.end(), byCost);
    for (Contender* c : population)
      if (!c->done && static_cast<int>(next.size()) < kElites) next.push_back(c);
    auto parent = [&]() -> const AssemblyGenome& {
      std::uniform_int_distribution<std::size_t> pick(0, population.size() - 1);
      const Contender* a = population[pick(rng)];
      const Contender* b = population[pick(rng)];
      return genome.at(byCost(a, b) ? a : b);
    };
    for (int draws = 0; static_cast<int>(next.size()) < kPopulation && draws < kDrawsPerMember * kPopulation; ++draws) {
      if (population.empty()) {
        add(space.random(rng));
        continue;
      }
      AssemblyGenome child = space.crossover(parent(), parent(), rng);
      space.mutate(child, rng);
      add(child);
    }
    generation(next);
    for (Contender* c : next) {
      if (level_over()) break;
      if (!step(*c)) {
        c->done = true;
        count(*c);
      }
    }
    population = next;
  }
}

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
  return requested > 0 ? requested : usableCores();
}

SearchSummary searchCandidates(const task::TaskSpec& task, const scene::Scene& scene, const SynthOptions& options,
                               const SearchStrategy& strategy, const run::ProgressFn& progress,
                               const run::Termination& termination) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("SynthOptions: " + why);
  const double t0 = termination.elapsed();
  SearchSummary summary;
  const std::vector<int> dofs = candidateLevels(task);
  const int rounds_per_candidate = strategy.roundsPerCandidate(options);
  const int threads = resolveThreads(options.threads);
  double best_cost = std::numeric_limits<double>::infinity();
  std::optional<Design> best_partial;
  std::optional<Design> refused;  // the first design `accept` refused
  int judged = 0, refused_dof = 0;
  bool stopped = false, judging_done = false;
  run::Progress prog;
  // A candidate's index drives its random streams: levels in turn, each in its order.
  int next_index = 0;
  // A shard records its rounds; the merge's search replays them (round_store.hpp).
  RoundStore* const record = options.shard ? options.store.get() : nullptr;
  RoundStore* const replay = !options.shard && options.store && options.store->claim() ? options.store.get() : nullptr;

  for (std::size_t li = 0; li < dofs.size() && !stopped && !judging_done; ++li) {
    const int dof = dofs[li];
    const bool last_level = li + 1 == dofs.size();
    const std::optional<std::vector<Candidate>> listed = racedCandidates(task, dof);
    const bool genetic = !listed;
    const int level_first = next_index;
    prog.candidates = listed ? level_first + static_cast<int>(listed->size()) : -1;  // -1: the genetic search
    LevelEffort& level = levelOf(summary, dof);
    if (genetic) level.search = "genetic";
    std::deque<Candidate> drawn;  // the genetic search's candidates (contenders refer to them)
    // Worker processes for the rounds of a raced level (round_farm.hpp); each makes its
    // own contender for each candidate it is given, on one thread.
    std::optional<RoundFarm> farm;
    std::vector<std::unique_ptr<Contender>> field;
    if (listed && threads > 1 && listed->size() > 1) {
      auto mine = std::make_shared<std::map<std::pair<int, int>, std::unique_ptr<Contender>>>();
      farm.emplace(threads, [&, mine](const RoundKey& k) {
        auto& c = (*mine)[{k.order, k.screen}];
        if (!c) {
          c = std::make_unique<Contender>((*listed)[k.order - level_first], k.order, task, scene, k.screen != 0);
          c->search = strategy.begin({c->index, c->candidate, c->chain, c->model, c->problem, options, 1, {}, c->screen});
        }
        return encodeRound(c->search->round(k.round, termination));
      });
      if (!farm->running()) farm.reset();
    }
    // A contender for candidate c at place `index` (a screen: of its class, at its first
    // member's place), or null when a part fixed to the world sits in an obstacle (no row
    // can fix that: the candidate is skipped; a screen's members are then entered alone).
    auto enter = [&](const Candidate& cand, bool last, int index, bool screen) -> Contender* {
      auto c = std::make_unique<Contender>(cand, index, task, scene, screen);
      const auto clashes = c->model.fixedClashes();
      if (!clashes.empty() && screen) return nullptr;
      if (!clashes.empty()) {
        ++summary.candidates_tried;
        const auto& k = clashes.front();
        summary.skipped.push_back({dof, c->candidate.modules, c->candidate.base_label, partName(c->chain, k.module),
                                   k.obstacle, k.shortfall});
        ++level.skipped;
        if (level.candidates == 0) level.outcome = "skipped";
        return nullptr;
      }
      Contender& me = *c;
      auto report = [&, order = c->order](const char* stage) {
        prog.dof = dof;
        prog.candidate = order + 1;
        prog.stage = stage;
        prog.best_cost = best_cost;
        prog.designs = static_cast<int>(summary.designs.size());
        prog.seeds_started = summary.seeds_started;
        prog.elapsed = termination.elapsed();
        if (progress) progress(prog);
      };
      me.search =
          strategy.begin({me.index, me.candidate, me.chain, me.model, me.problem, options, threads, report, screen});
      me.report = report;
      // The last candidate keeps starting rounds until it is solved, given up on
      // evidence, or the run is stopped.
      me.last = last;
      field.push_back(std::move(c));
      return &me;
    };
    // A contender that ran is counted in its level once it ends (or the level does); a
    // screen that did not reach every target also counts its members as screened out.
    auto count = [&](Contender& c) {
      if (c.counted || !c.reached) return;
      c.counted = true;
      const bool first = level.candidates + level.screens == 0;
      ++(c.screen ? level.screens : level.candidates);
      level.starts += c.starts;
      level.minima += c.tally.minima();
      level.seen_once += c.tally.seenOnce();
      level.new_minimum_chance =
          first ? c.tally.newMinimumChance() : std::max(level.new_minimum_chance, c.tally.newMinimumChance());
      // Members are screened out by a screen that ended without reaching every target
      // (given up, round budget spent, left behind), not by one the level's end stopped.
      if (c.screen && !c.passed && c.outcome != "stopped" && (c.ended || c.outcome == "left behind")) {
        level.screened += static_cast<int>(c.members.size());
        summary.candidates_tried += static_cast<int>(c.members.size());
      }
      // A level's outcome: solved if a candidate was; else what ended its last candidate
      // (or the last screen that ended its class).
      if (level.outcome != "solved" && !c.passed) level.outcome = c.outcome;
    };
    // What a round of contender c adds to its evidence, and whether that gives it up.
    auto addEvidence = [&](Contender& c, const RoundOutcome& out) {
      summary.seeds_started += out.starts;
      summary.seeding_s += out.seeding_s;
      c.starts += out.starts;
      for (const double m : out.minima) c.tally.add(m);
      best_cost = std::min(best_cost, out.best_cost);
      c.best_cost = std::min(c.best_cost, out.best_cost);
    };
    auto givenUp = [&](const Contender& c) {
      return c.tally.starts() >= options.give_up_min_starts && c.tally.newMinimumChance() <= options.give_up_chance;
    };
    // Round `round` of contender c: recorded by a shard, else from a worker, else run here.
    auto roundOf = [&](Contender& c, int round) {
      const RoundKey key{c.order, c.screen, round};
      if (replay)
        if (const std::string* bytes = replay->find(key)) return decodeRound(*bytes, c.candidate, c.chain, c.problem);
      std::optional<std::string> bytes;
      if (farm) bytes = farm->take(key, termination, [&] { c.report(c.screen ? "screening" : "nlp"); });
      RoundOutcome out = bytes ? decodeRound(*bytes, c.candidate, c.chain, c.problem) : c.search->round(round, termination);
      // A round the stop cut short is not the round a whole run plays.
      if (record && !termination.stop()) record->put(key, bytes ? std::move(*bytes) : encodeRound(out));
      return out;
    };
    // The rounds the race will want, for the workers to run meanwhile: at a round's
    // start this round's, then (a guess: a contender may end in this one) the next
    // round's of the same contenders, so no worker waits for the race between its
    // rounds. `now`: only these contenders' next rounds, before those named (a screen's
    // members, a generation's contenders).
    auto ahead = [&](const std::vector<Contender*>& cs, bool now) {
      if (!farm) return;
      std::vector<RoundKey> keys;
      for (int later = 0; later < (now ? 1 : 2); ++later)
        for (const Contender* c : cs) {
          const RoundKey key{c->order, c->screen, c->rounds + later};
          if ((c->last || key.round < rounds_per_candidate) && !(replay && replay->find(key))) keys.push_back(key);
        }
      farm->expect(keys, now);
    };
    // The genetic search's workers are forked at each generation, its contenders entered:
    // each worker runs rounds on its copy of them.
    auto generation = [&](const std::vector<Contender*>& next) {
      farm.reset();
      if (threads <= 1 || next.size() < 2) return;
      farm.emplace(threads, [&](const RoundKey& k) {
        for (const auto& c : field)
          if (c->order == k.order && c->screen == (k.screen != 0)) return encodeRound(c->search->round(k.round, termination));
        throw std::logic_error("a round of a contender not entered");
      });
      if (!farm->running()) return farm.reset();
      ahead(next, true);
    };
    // Contender c's next round and its evidence, or nothing when its round budget is
    // spent (outcome: round budget spent) or the run is stopped.
    auto play = [&](Contender& c) -> std::optional<RoundOutcome> {
      c.reached = true;
      const int round = c.rounds++;
      if (!c.last && round >= rounds_per_candidate) return std::nullopt;
      if (termination.stop()) {
        stopped = true;
        c.outcome = "stopped";
        return std::nullopt;
      }
      RoundOutcome out = roundOf(c, round);
      addEvidence(c, out);
      return out;
    };
    // A round's partial design, kept when it beats the best; a screen's is made again on
    // its candidate's own chain first (the screen's has no limits to write or check).
    auto offerPartial = [&](const Contender& c, std::optional<Design> partial) {
      if (!partial || partial->reached.empty() || (best_partial && !betterPartial(*partial, *best_partial))) return;
      if (c.screen) partial = onOwnChain(task, scene, *partial);
      if (partial && (!best_partial || betterPartial(*partial, *best_partial))) best_partial = std::move(partial);
    };
    // One round of contender c; false when it is done.
    auto step = [&](Contender& c) {
      summary.candidates_tried += !c.reached;
      std::optional<RoundOutcome> played = play(c);
      if (!played) return false;
      RoundOutcome& out = *played;
      summary.seeds_converged += out.converged;
      summary.nlp_s += out.nlp_s;
      summary.nlp_longest_s = std::max(summary.nlp_longest_s, out.nlp_longest_s);
      summary.nlp_solves += out.nlp_solves;
      summary.nlp_iterations += out.nlp_iterations;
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
      offerPartial(c, std::move(out.partial));
      c.report("seeding");
      if (givenUp(c)) {
        c.outcome = "given up on evidence";
        return false;
      }
      return true;
    };
    // One round of a screen: the same starts without the NLP; false once a start reaches
    // every target (its members are then entered), or when given up as a candidate is.
    auto screenStep = [&](Contender& c) {
      std::optional<RoundOutcome> out = play(c);
      if (!out) return false;
      offerPartial(c, std::move(out->partial));
      if (out->converged > 0) {
        c.passed = true;
        c.outcome = "reached every target";
        return false;
      }
      c.report("screening");
      if (givenUp(c)) {
        c.outcome = "given up on evidence";
        return false;
      }
      return true;
    };
    const std::size_t designs_before = summary.designs.size();
    auto level_over = [&] { return stopped || judging_done || (!summary.designs.empty() && !options.everyCandidate()); };
    if (genetic && options.shard && options.shard->index != 0) {
      level.outcome = "searched by shard 0";
    } else if (genetic) {
      auto enterDrawn = [&](const Candidate& cand, bool last) { return enter(cand, last, next_index++, false); };
      searchByGenes(AssemblySpace(task, dof), drawn, enterDrawn, step, count, level_over, options.rng_seed, dof,
                    generation);
      farm.reset();
    } else {
      // Candidate ci keeps its place level_first + ci (its streams) whether or not a
      // screen comes first. A class of twins is entered as its screen, the rest as
      // themselves; a screen that reaches every target enters its members.
      const int n = static_cast<int>(listed->size());
      next_index = level_first + n;
      auto enterListed = [&](int ci) { return enter((*listed)[ci], last_level && ci + 1 == n, level_first + ci, false); };
      std::vector<Contender*> active;
      const std::vector<TwinClass> classes = strategy.screens()
                                                 ? kinematicClasses(task.catalog, *listed)
                                                 : std::vector<TwinClass>();
      // A shard's slice: the level's entries (a class of twins, or a candidate alone) by
      // their first candidate's place, every count-th from its index.
      std::vector<int> entry_of(n, -1);
      for (const TwinClass& k : classes)
        if (k.size() >= 2)
          for (const int ci : k) entry_of[ci] = k.front();
      std::vector<int> entry_rank(n, 0);
      for (int ci = 0, rank = 0; ci < n; ++ci) {
        if (entry_of[ci] < 0) entry_of[ci] = ci;
        if (entry_of[ci] == ci) entry_rank[ci] = rank++;
      }
      auto inSlice = [&](int ci) {
        return !options.shard || entry_rank[entry_of[ci]] % options.shard->count == options.shard->index;
      };
      std::vector<char> screened(n, 0);
      for (const TwinClass& k : classes) {
        if (k.size() < 2) continue;
        if (!inSlice(k.front())) {
          for (const int ci : k) screened[ci] = 1;
          continue;
        }
        if (Contender* c = enter((*listed)[k.front()], false, level_first + k.front(), true)) {
          c->members = k;
          active.push_back(c);
          for (const int ci : k) screened[ci] = 1;
        }
      }
      for (int ci = 0; ci < n; ++ci)
        if (!screened[ci] && inSlice(ci))
          if (Contender* c = enterListed(ci)) active.push_back(c);
      std::stable_sort(active.begin(), active.end(), [](const Contender* a, const Contender* b) { return a->order < b->order; });
      auto joined = [&](Contender& c) {
        std::vector<Contender*> members;
        if (c.screen && c.passed)
          for (const int ci : c.members)
            if (Contender* m = enterListed(ci)) members.push_back(m);
        return members;
      };
      auto stepEither = [&](Contender& c) {
        const bool going = c.screen ? screenStep(c) : step(c);
        c.ended = !going;
        return going;
      };
      if (options.shard)  // every contender of the slice to its own end, no cuts: the merge races them
        race(active, stepEither, count, [&] { return stopped; }, [] { return true; }, joined, true, ahead);
      else
        race(active, stepEither, count, level_over, [&] { return summary.designs.size() > designs_before; }, joined,
             options.everyCandidate(), ahead);
    }
    for (auto& c : field) count(*c);
    if (genetic && level.outcome != "solved" && !judging_done) level.outcome = "generations spent";
    stopped = stopped || termination.stop();
    if (stopped && level.outcome != "solved") level.outcome = "stopped";
    if (!summary.designs.empty()) break;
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
