// What a round of starts costs beyond its work: runParallel (threads kept between calls,
// src/synth/parallel.cpp) against threads started for every call, for one round of 8
// starts of 100 us each with `gap` us of the caller's own work between rounds (the race's
// bookkeeping; 2000 us: long enough for the kept threads to fall asleep). The ideal on 2
// threads is 400 us per round. See bench/README.md ("Parallel starts").
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "parallel.hpp"

namespace {

void busy(double us) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() < us) {
  }
}

// The scheme before the kept threads: one thread started per worker and call.
void startedPerCall(int threads, int items, const std::function<void(int, int)>& work) {
  std::atomic<int> next{0};
  auto share = [&](int worker) {
    for (int i = next++; i < items; i = next++) work(worker, i);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(share, w);
  share(0);
  for (auto& t : pool) t.join();
}

template <bool kKept>
void BM_Round(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const double gap_us = static_cast<double>(state.range(1));
  const std::function<void(int, int)> start = [](int, int) { busy(100.0); };
  for (auto _ : state) {
    busy(gap_us);
    const auto t0 = std::chrono::steady_clock::now();
    if (kKept)
      modsynth::synth::runParallel(threads, 8, start);
    else
      startedPerCall(threads, 8, start);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

}  // namespace

BENCHMARK_TEMPLATE(BM_Round, true)->ArgsProduct({{2}, {100, 2000}})->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Round, false)->ArgsProduct({{2}, {100, 2000}})->UseManualTime()->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
