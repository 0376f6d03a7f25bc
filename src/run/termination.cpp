#include "modsynth/run/termination.hpp"

#include <algorithm>
#include <cmath>

namespace modsynth::run {
namespace {

Termination::Clock::time_point deadlineAfter(Termination::Clock::time_point now, double seconds) {
  // Anything beyond a year is "never": it also keeps the duration cast from overflowing.
  if (!(seconds < 3.15e7)) return Termination::Clock::time_point::max();
  return now + std::chrono::duration_cast<Termination::Clock::duration>(
                   std::chrono::duration<double>(std::max(0.0, seconds)));
}

}  // namespace

Termination::Termination() : record_(std::make_shared<Record>()) {}

Termination::Termination(double seconds, const std::atomic<bool>* cancel)
    : record_(std::make_shared<Record>()), cancel_(cancel) {
  deadline_ = deadlineAfter(record_->start, seconds);
}

Termination Termination::within(double seconds) const {
  Termination child = *this;
  child.deadline_ = std::min(deadline_, deadlineAfter(Clock::now(), seconds));
  return child;
}

bool Termination::stop() const {
  if (cancelRequested()) {
    record_->cancel.store(true);
    return true;
  }
  if (deadline_ != Clock::time_point::max() && Clock::now() >= deadline_) {
    record_->deadline.store(true);
    return true;
  }
  return false;
}

double Termination::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - record_->start).count();
}

double Termination::remaining() const {
  if (deadline_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

}  // namespace modsynth::run
