#include "modsynth/synth/round_store.hpp"

#include <stdexcept>
#include <string_view>

#include "byte_stream.hpp"

namespace modsynth::synth {
namespace {

constexpr std::string_view kHeader = "modsynth rounds 1\n";

}  // namespace

bool RoundStore::add(const RoundStore& other) {
  for (const auto& [key, bytes] : other.rounds_) {
    const auto [it, added] = rounds_.emplace(key, bytes);
    if (!added && it->second != bytes) return false;
  }
  return true;
}

std::string RoundStore::encode() const {
  ByteWriter w;
  w.put(static_cast<std::uint64_t>(rounds_.size()));
  for (const auto& [key, bytes] : rounds_) {
    w.put(key.order), w.put(key.screen), w.put(key.round);
    w.putBytes(bytes);
  }
  return std::string(kHeader) + w.take();
}

RoundStore RoundStore::decode(const std::string& text, const std::string& what) {
  const std::string bad = what + ": not a shard's rounds file (cut short or another format)";
  if (text.compare(0, kHeader.size(), kHeader) != 0) throw std::runtime_error(bad);
  ByteReader r(std::string_view(text).substr(kHeader.size()), bad);
  RoundStore store;
  for (auto n = r.get<std::uint64_t>(); n > 0; --n) {
    RoundKey key;
    key.order = r.get<std::int32_t>();
    key.screen = r.get<std::int32_t>();
    key.round = r.get<std::int32_t>();
    store.rounds_[key] = std::string(r.bytes());
  }
  if (!r.done()) throw std::runtime_error(bad);
  return store;
}

}  // namespace modsynth::synth
