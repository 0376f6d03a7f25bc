#pragma once
// Internal to synth: rounds of a level's candidates run in worker processes, each with
// its own Ipopt and MUMPS (MUMPS keeps global state and is not thread-safe, so threads
// would solve one NLP at a time). The workers are forked when a level (or a generation
// of the genetic search) begins; a round depends only on its number and its candidate
// (CandidateSearch::round), so where it runs does not change it. The caller names the
// rounds it will want, in order (expect), and takes each when its turn comes (take):
// idle workers run the next named ones meanwhile. What the caller never takes is thrown
// away with the farm; a worker that fails costs only time (the caller runs the round).
#include <sys/types.h>

#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "modsynth/run/termination.hpp"
#include "modsynth/synth/round_store.hpp"

namespace modsynth::synth {

class RoundFarm {
 public:
  /// `work` runs one round in a worker and returns it encoded (round_record.hpp).
  using Work = std::function<std::string(const RoundKey&)>;
  RoundFarm(int workers, Work work);
  ~RoundFarm();
  RoundFarm(const RoundFarm&) = delete;
  RoundFarm& operator=(const RoundFarm&) = delete;

  /// Whether any worker started.
  bool running() const { return !workers_.empty(); }
  /// The rounds the caller will want from now on, in order: they replace those named
  /// before that no worker has started (`first`: they go before those instead).
  void expect(const std::vector<RoundKey>& keys, bool first);
  /// The round's bytes; nullopt when no worker could run it (the caller runs it) or the
  /// run was stopped while it waited. `waiting` is called every 0.1 s meanwhile (progress).
  std::optional<std::string> take(const RoundKey& key, const run::Termination& termination,
                                  const std::function<void()>& waiting);

 private:
  struct Worker {
    pid_t pid = -1;
    int fd = -1;  // the parent's end of its socket: rounds out, encoded rounds back
    std::optional<RoundKey> busy;
  };
  void start(int workers);
  void dispatch();
  bool send(Worker& w, const RoundKey& key);
  void receive(Worker& w);
  void retire(Worker& w);
  bool pending(const RoundKey& key) const;

  Work work_;
  std::vector<Worker> workers_;
  std::deque<RoundKey> queue_;   // named, not yet sent, in the order wanted
  std::set<RoundKey> queued_;    // the same keys, to look them up
  std::map<RoundKey, std::optional<std::string>> done_;  // nullopt: the worker failed it
};

}  // namespace modsynth::synth
