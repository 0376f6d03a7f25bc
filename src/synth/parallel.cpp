#include "parallel.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <climits>
#include <cstdint>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace modsynth::synth {
namespace {

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Worker threads kept between calls, one set per calling thread. On this project's VM a
// new thread, or a sleeping one woken, starts its share 0.1-0.8 ms late, and a DoF level
// that fails runs its rounds of starts back to back a few ms apart (romiti-peg-in-hole:
// 3,500 rounds), so a worker that finished waits for the next round spinning for a while
// before it sleeps. The pool is never destroyed: its threads are detached and sleep at
// exit, and a forked child (which has none of them) runs every item itself.
class WorkerPool {
 public:
  void run(int threads, int items, const std::function<void(int, int)>& work) {
    grow(threads - 1);
    work_ = &work;
    items_ = items;
    next_.store(0, std::memory_order_relaxed);
    exited_.store(0, std::memory_order_relaxed);
    error_ = nullptr;
    error_item_ = INT_MAX;
    allowed_ = std::min(threads - 1, started_);
    slots_.store(allowed_, std::memory_order_release);
    {
      std::lock_guard<std::mutex> lock(mutex_);  // a worker about to sleep sees the new job
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    share(0);
    // The job closes; only workers that entered it may still be reading it.
    const int entered = allowed_ - slots_.exchange(0, std::memory_order_acq_rel);
    while (exited_.load(std::memory_order_acquire) != entered) relax();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // Every item runs; an item that throws is kept, the lowest one's exception wins (the
  // one a serial run would have thrown), and the caller rethrows it once every worker
  // has left the job.
  void share(int worker) {
    for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < items_;
         i = next_.fetch_add(1, std::memory_order_relaxed)) {
      try {
        (*work_)(worker, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (i < error_item_) error_item_ = i, error_ = std::current_exception();
      }
    }
  }

  void grow(int workers) {
    while (started_ < workers && !refused_) {
      try {
        std::thread(&WorkerPool::serve, this).detach();
        ++started_;
        // Spinning workers and the caller each want a core; beyond the usable cores they
        // would slow the caller's work between jobs.
        spin_ = started_ < usableCores();
      } catch (const std::system_error&) {
        refused_ = true;  // no more threads: those started and the caller take every item
      }
    }
  }

  void serve() {
    std::uint64_t seen = 0;
    for (;;) {
      const auto idle_since = std::chrono::steady_clock::now();
      for (int n = 1; generation_.load(std::memory_order_acquire) == seen; ++n) {
        if (!spin_ || (n % 64 == 0 && std::chrono::steady_clock::now() - idle_since > kSpin)) {
          std::unique_lock<std::mutex> lock(mutex_);
          wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
        } else {
          relax();
        }
      }
      seen = generation_.load(std::memory_order_acquire);
      // Enter the open job (a slot left), or wait for the next one.
      int s = slots_.load(std::memory_order_acquire);
      while (s > 0 && !slots_.compare_exchange_weak(s, s - 1, std::memory_order_acq_rel)) {
      }
      if (s <= 0) continue;
      share(1 + allowed_ - s);  // slots are taken allowed_, allowed_ - 1, ...: workers 1 .. allowed_
      exited_.fetch_add(1, std::memory_order_release);
    }
  }

  static constexpr std::chrono::microseconds kSpin{500};

  int started_ = 0;
  bool refused_ = false;
  std::atomic<bool> spin_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};
  // The job: written by the caller before slots_ opens, read by the workers that entered.
  const std::function<void(int, int)>* work_ = nullptr;
  int items_ = 0, allowed_ = 0;
  std::atomic<int> next_{0}, slots_{0}, exited_{0};
  std::mutex error_mutex_;
  std::exception_ptr error_;
  int error_item_ = INT_MAX;
};

}  // namespace

int usableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {
bool serial_only = false;
}  // namespace

void runSeriallyInThisProcess() { serial_only = true; }

void runParallel(int threads, int items, const std::function<void(int worker, int item)>& work) {
  if (threads <= 1 || items <= 1 || serial_only) {
    for (int i = 0; i < items; ++i) work(0, i);
    return;
  }
  thread_local WorkerPool* pool = new WorkerPool;  // never freed: see WorkerPool
  pool->run(threads, items, work);
}

}  // namespace modsynth::synth
