#pragma once
// Internal to synth: runs work(worker, item) for item = 0..items-1 on up to `threads`
// threads, item i on worker i % threads. Results must be merged by item index, never by
// finishing order. If the system refuses a thread, its items run on the calling thread.
#include <functional>
#include <system_error>
#include <thread>
#include <vector>

namespace modsynth::synth {

inline void runParallel(int threads, int items, const std::function<void(int worker, int item)>& work) {
  auto share = [&](int worker) {
    for (int i = worker; i < items; i += threads) work(worker, i);
  };
  if (threads <= 1 || items <= 1) {
    for (int i = 0; i < items; ++i) work(0, i);
    return;
  }
  std::vector<std::thread> pool;
  int started = 1;  // worker 0 is this thread
  for (; started < threads; ++started) {
    try {
      pool.emplace_back(share, started);
    } catch (const std::system_error&) {
      break;  // no more threads: the rest run here, after worker 0's share
    }
  }
  share(0);
  for (int w = started; w < threads; ++w) share(w);
  for (auto& t : pool) t.join();
}

}  // namespace modsynth::synth
