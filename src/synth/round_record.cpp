#include "modsynth/synth/round_record.hpp"

#include <cstdint>
#include <stdexcept>

#include "byte_stream.hpp"

namespace modsynth::synth {
namespace {

constexpr std::uint32_t kMagic = 0x6d735231;  // "msR1"

std::vector<double> pointOf(const Design& d) {
  std::vector<double> x(d.d.data(), d.d.data() + d.d.size());
  for (const auto& q : d.waypoints) x.insert(x.end(), q.data(), q.data() + q.size());
  return x;
}

void putDesign(ByteWriter& w, const std::optional<Design>& d) {
  w.put<std::uint8_t>(d ? 1 : 0);
  if (!d) return;
  w.put(pointOf(*d));
  w.put(d->cost);
  w.put(static_cast<std::int32_t>(d->nlp_status));
  w.put(static_cast<std::int32_t>(d->ipopt_status));
  w.put<std::uint8_t>(d->optimized | d->from_seed << 1 | d->path_holds << 2);
}

std::optional<Design> getDesign(ByteReader& r, const Candidate& c, const model::Chain& chain, const DesignProblem& p) {
  if (r.get<std::uint8_t>() == 0) return std::nullopt;
  const std::vector<double> x = r.doubles();
  if (static_cast<int>(x.size()) != p.numVariables()) throw std::runtime_error("a recorded round is for another candidate");
  ProblemWorkspace ws(p);
  Design d = makeDesign(c, chain, p, Eigen::Map<const Eigen::VectorXd>(x.data(), p.numVariables()), ws);
  d.cost = r.get<double>();
  d.nlp_status = static_cast<NlpStatus>(r.get<std::int32_t>());
  d.ipopt_status = r.get<std::int32_t>();
  const auto flags = r.get<std::uint8_t>();
  d.optimized = flags & 1;
  d.from_seed = flags & 2;
  d.path_holds = flags & 4;
  return d;
}

}  // namespace

std::string encodeRound(const RoundOutcome& out) {
  ByteWriter w;
  w.put(kMagic);
  putDesign(w, out.solved);
  putDesign(w, out.partial);
  w.put(static_cast<std::int32_t>(out.starts));
  w.put(static_cast<std::int32_t>(out.converged));
  w.put(out.best_cost);
  w.put(out.minima);
  w.put(out.seeding_s);
  w.put(out.nlp_s);
  w.put(out.nlp_longest_s);
  w.put(static_cast<std::int32_t>(out.nlp_solves));
  w.put(static_cast<std::int32_t>(out.nlp_iterations));
  return w.take();
}

RoundOutcome decodeRound(std::string_view bytes, const Candidate& candidate, const model::Chain& chain,
                         const DesignProblem& problem) {
  ByteReader r(bytes, "a recorded round is cut short");
  if (r.get<std::uint32_t>() != kMagic) throw std::runtime_error("not a recorded round");
  RoundOutcome out;
  out.solved = getDesign(r, candidate, chain, problem);
  out.partial = getDesign(r, candidate, chain, problem);
  out.starts = r.get<std::int32_t>();
  out.converged = r.get<std::int32_t>();
  out.best_cost = r.get<double>();
  out.minima = r.doubles();
  out.seeding_s = r.get<double>();
  out.nlp_s = r.get<double>();
  out.nlp_longest_s = r.get<double>();
  out.nlp_solves = r.get<std::int32_t>();
  out.nlp_iterations = r.get<std::int32_t>();
  if (!r.done()) throw std::runtime_error("a recorded round has bytes left over");
  return out;
}

}  // namespace modsynth::synth
