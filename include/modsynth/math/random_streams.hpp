#pragma once
// Every random stream of a run is derived here, from the task's rng_seed and the
// position of the work it drives, never from time or thread: the same task, rng_seed
// and thread count give the same answer bit for bit.
#include <cstdint>

namespace modsynth::math {

/// SplitMix64's finalizer: decorrelates nearby integers.
std::uint64_t splitMix(std::uint64_t x);

/// The seed of one stream: splitMix(splitMix(splitMix(rng_seed) ^ a) ^ b).
/// Uses: multi-start (a = candidate, b = start), GA (a = candidate, b = kGaStream + run),
/// planning (a = kPlanStream + round * 1024 + design, b = segment).
std::uint64_t streamSeed(std::uint64_t rng_seed, std::uint64_t a, std::uint64_t b);

/// Offsets that keep the streams of different stages apart.
constexpr std::uint64_t kGaStream = 1ull << 40;
constexpr std::uint64_t kPlanStream = 1ull << 41;

}  // namespace modsynth::math
