#pragma once
// When a run stops: a deadline and a cancel flag, passed to every stage (seeding, the
// NLP, the GA, planning), in the spirit of OMPL's PlannerTerminationCondition. Budgets
// that shape an answer count work; this only stops a run, and remembers that it did,
// so the result can say so (`time_limited`, `cancelled`).
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

namespace modsynth::run {

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops.
  Termination();
  /// Stops `seconds` from now (infinity: never), or as soon as `*cancel` is true
  /// (`cancel` may be null; it must outlive this object and its children).
  explicit Termination(double seconds, const std::atomic<bool>* cancel = nullptr);

  /// A child that also stops `seconds` from now; it shares the cancel flag and the
  /// record of what stopped a run.
  Termination within(double seconds) const;

  /// Whether the run should stop now. A true answer is recorded: see stoppedBy*().
  bool stop() const;
  bool cancelRequested() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  /// The cancel flag itself (null without one), for a stage that waits on something else.
  const std::atomic<bool>* cancelFlag() const { return cancel_; }

  /// Whether some stage stopped early because of the deadline (or of a cancel).
  bool stoppedByDeadline() const { return record_->deadline.load(); }
  bool stoppedByCancel() const { return record_->cancel.load(); }

  /// Seconds since the root termination was made, and until this one's deadline.
  double elapsed() const;
  double remaining() const;

 private:
  struct Record {
    std::atomic<bool> deadline{false}, cancel{false};
    Clock::time_point start = Clock::now();
  };
  std::shared_ptr<Record> record_;
  Clock::time_point deadline_ = Clock::time_point::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace modsynth::run
