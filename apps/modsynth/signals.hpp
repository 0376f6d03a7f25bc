#pragma once
// SIGINT and SIGTERM (Ctrl-C, Slurm's time limit, scancel): the first asks the run to
// stop, and the best result so far is still checked and written; a second exits at
// once (status 130 or 143), leaving the output folder as it was before the run.
// SIGUSR1 (what `batch` sends its children) asks for the stop without counting.
#include <atomic>

namespace modsynth::cli {

/// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& installStopHandlers();

}  // namespace modsynth::cli
