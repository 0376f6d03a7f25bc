#pragma once
// A round's outcome (search_strategy.hpp) as bytes, to pass it between processes: the
// search's worker processes (round_farm) and the shards of one search (round_store.hpp).
// Its designs travel as their points and are made again by makeDesign on the receiver's
// own chain and problem: the same computation on the same numbers, so the same Design
// bit for bit. Times travel too (they are reported, never used).
#include <string>
#include <string_view>

#include "modsynth/synth/search_strategy.hpp"

namespace modsynth::synth {

std::string encodeRound(const RoundOutcome& out);

/// Throws std::runtime_error when `bytes` is not a round encoded for this candidate
/// (another point size, or cut short).
RoundOutcome decodeRound(std::string_view bytes, const Candidate& candidate, const model::Chain& chain,
                         const DesignProblem& problem);

}  // namespace modsynth::synth
