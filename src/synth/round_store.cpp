#include "modsynth/synth/round_store.hpp"

#include <cstring>
#include <stdexcept>
#include <string_view>


namespace modsynth::synth {
namespace {

constexpr std::string_view kHeader = "modsynth rounds 1\n";

template <typename T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

bool RoundStore::add(const RoundStore& other) {
  for (const auto& [key, bytes] : other.rounds_) {
    const auto [it, added] = rounds_.emplace(key, bytes);
    if (!added && it->second != bytes) return false;
  }
  return true;
}

std::string RoundStore::encode() const {
  std::string out(kHeader);
  append<std::uint64_t>(out, rounds_.size());
  for (const auto& [key, bytes] : rounds_) {
    append(out, key.order), append(out, key.screen), append(out, key.round);
    append<std::uint64_t>(out, bytes.size());
    out += bytes;
  }
  return out;
}

RoundStore RoundStore::decode(const std::string& text, const std::string& what) {
  std::size_t at = 0;
  auto bad = [&] { return std::runtime_error(what + ": not a shard's rounds file (cut short or another format)"); };
  auto get = [&](auto& v) {
    if (text.size() - at < sizeof v) throw bad();
    std::memcpy(&v, text.data() + at, sizeof v);
    at += sizeof v;
  };
  if (text.compare(0, kHeader.size(), kHeader) != 0) throw bad();
  at = kHeader.size();
  std::uint64_t n = 0;
  get(n);
  RoundStore store;
  for (std::uint64_t i = 0; i < n; ++i) {
    RoundKey key;
    std::uint64_t size = 0;
    get(key.order), get(key.screen), get(key.round), get(size);
    if (text.size() - at < size) throw bad();
    store.rounds_[key] = text.substr(at, size);
    at += size;
  }
  if (at != text.size()) throw bad();
  return store;
}

}  // namespace modsynth::synth
