#pragma once
// Internal to synth: runs work(worker, item) for item = 0..items-1 on up to `threads`
// threads, the calling one among them (worker 0). Items go to whichever worker is free
// next (starts differ in cost), so `worker` (0 .. threads - 1, never two items at once)
// only names the caller's scratch space: work must not depend on which worker runs an
// item, and results must be merged by item index, never by finishing order. The other
// workers are threads kept between calls (parallel.cpp); if the system refuses one,
// the others take its items. If items throw, the call rethrows the exception of the
// lowest such item after every worker has finished (a serial run stops at that item).
#include <functional>

namespace modsynth::synth {

void runParallel(int threads, int items, const std::function<void(int worker, int item)>& work);

/// The CPUs this process may run on (its affinity mask: a Slurm allocation or `taskset`
/// gives fewer than the machine has), at least 1.
int usableCores();

/// From now on this process runs every item of runParallel itself: a forked worker
/// (round_farm.hpp) has none of its parent's pool threads.
void runSeriallyInThisProcess();

}  // namespace modsynth::synth
