#pragma once
// One search spread over shards (`modsynth synth --shard I/N`): each shard plays the
// contenders of its slice of every level to their own end and records every round; the
// merge runs the whole search again with each recorded round taken as it was recorded
// instead of solved. A round depends only on its number and its candidate
// (search_strategy.hpp), so the merge's search is the one-process search, and every
// decision between candidates (the race, the ranking, the level's end) is made there.
// A round no shard recorded (a shard stopped early) is run by the merge itself.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>

namespace modsynth::synth {

/// A round of one contender of a search: its place in the candidate list (levels in
/// turn), whether it is a screen of a kinematic class, the round's number.
struct RoundKey {
  std::int32_t order = 0;
  std::int32_t screen = 0;
  std::int32_t round = 0;
  bool operator<(const RoundKey& o) const {
    return std::tie(order, screen, round) < std::tie(o.order, o.screen, o.round);
  }
  bool operator==(const RoundKey& o) const {
    return std::tie(order, screen, round) == std::tie(o.order, o.screen, o.round);
  }
};

/// Shard `index` of `count` (0 <= index < count): the level's entries (a kinematic
/// class's screen, or a candidate alone) in candidate order, every count-th from index.
/// A level searched by the genetic search (no list to slice) is shard 0's.
struct ShardSlice {
  int index = 0;
  int count = 1;
};

/// The encoded rounds (round_record.hpp) of one search, by key.
class RoundStore {
 public:
  void put(const RoundKey& key, std::string bytes) { rounds_[key] = std::move(bytes); }
  const std::string* find(const RoundKey& key) const {
    const auto it = rounds_.find(key);
    return it == rounds_.end() ? nullptr : &it->second;
  }
  std::size_t size() const { return rounds_.size(); }
  /// Adds another shard's rounds; false when a key is in both with other bytes.
  bool add(const RoundStore& other);
  /// The first search that asks replays the store (the pipeline's first search is the
  /// one the shards ran); every later one is told no.
  bool claim() { return !claimed_ && (claimed_ = true); }

  /// As the file `modsynth synth --shard` writes (rounds.bin): a header line, then per
  /// round its key and its bytes. decode throws std::runtime_error naming `what` when
  /// `bytes` is not one.
  std::string encode() const;
  static RoundStore decode(const std::string& bytes, const std::string& what);

 private:
  std::map<RoundKey, std::string> rounds_;
  bool claimed_ = false;
};

}  // namespace modsynth::synth
