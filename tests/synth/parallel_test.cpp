// runParallel: every item runs once, on a worker below the thread count that runs one
// item at a time, whether the pool's threads are spinning, asleep or not yet started;
// an item's exception reaches the caller after the workers are done.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sched.h>

#include "modsynth/synth/candidate_search.hpp"
#include "parallel.hpp"

namespace modsynth::synth {
namespace {

void checkCall(int threads, int items) {
  std::vector<std::atomic<int>> runs(items);
  std::vector<std::atomic<int>> busy(std::max(threads, 1));
  std::atomic<int> overlaps{0}, out_of_range{0};
  runParallel(threads, items, [&](int worker, int item) {
    if (worker < 0 || worker >= std::max(threads, 1)) {
      ++out_of_range;
      return;
    }
    if (busy[worker].exchange(1) != 0) ++overlaps;
    ++runs[item];
    std::this_thread::sleep_for(std::chrono::microseconds(item % 3 == 0 ? 50 : 5));  // uneven items
    busy[worker].store(0);
  });
  for (int i = 0; i < items; ++i) EXPECT_EQ(runs[i].load(), 1) << "threads " << threads << ", item " << i;
  EXPECT_EQ(overlaps.load(), 0) << "threads " << threads;
  EXPECT_EQ(out_of_range.load(), 0) << "threads " << threads;
}

TEST(RunParallel, EveryItemOnceOnOneWorkerAtATime) {
  for (int rep = 0; rep < 20; ++rep)
    for (int threads : {1, 2, 3, 5})
      for (int items : {0, 1, 2, 7, 16}) checkCall(threads, items);
}

TEST(RunParallel, AfterTheWorkersFellAsleep) {
  for (int rep = 0; rep < 5; ++rep) {
    checkCall(2, 8);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));  // longer than the workers spin
    checkCall(4, 9);
  }
}

TEST(RunParallel, RethrowsTheLowestThrowingItemOnceEveryWorkerLeft) {
  for (int threads : {1, 2, 3}) {
    std::atomic<int> running{0}, after{0};
    try {
      runParallel(threads, 12, [&](int, int item) {
        ++running;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --running;
        if (item == 5 || item == 3) throw std::runtime_error(std::to_string(item));
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "3") << "threads " << threads;
      after = running.load();  // no worker is still inside an item
    }
    EXPECT_EQ(after.load(), 0) << "threads " << threads;
  }
}

// "Every core" is the cores this process may run on: a Slurm allocation or `taskset`
// narrows the affinity mask, and threads beyond it would only take turns.
TEST(UsableCores, FollowTheAffinityMask) {
  cpu_set_t all;
  ASSERT_EQ(0, sched_getaffinity(0, sizeof(all), &all));
  EXPECT_EQ(usableCores(), CPU_COUNT(&all));
  EXPECT_EQ(resolveThreads(0), CPU_COUNT(&all));
  EXPECT_EQ(resolveThreads(3), 3);
  int first = 0;
  while (!CPU_ISSET(first, &all)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(0, sched_setaffinity(0, sizeof(one), &one));  // this thread only
  EXPECT_EQ(usableCores(), 1);
  EXPECT_EQ(resolveThreads(0), 1);
  ASSERT_EQ(0, sched_setaffinity(0, sizeof(all), &all));
}

}  // namespace
}  // namespace modsynth::synth
