#include "modsynth/math/random_streams.hpp"

namespace modsynth::math {

std::uint64_t splitMix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t streamSeed(std::uint64_t rng_seed, std::uint64_t a, std::uint64_t b) {
  return splitMix(splitMix(splitMix(rng_seed) ^ a) ^ b);
}

}  // namespace modsynth::math
