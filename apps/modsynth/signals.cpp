#include "signals.hpp"

#include <signal.h>
#include <unistd.h>

namespace modsynth::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};

extern "C" void onStopSignal(int sig) {
  if (g_signals.fetch_add(1) > 0) _exit(128 + sig);  // the second signal: at once (async-signal-safe)
  g_stop.store(true);
}

// What `batch` sends its children: a stop that never counts as the second signal.
extern "C" void onStopRequest(int) { g_stop.store(true); }

}  // namespace

const std::atomic<bool>& installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sa.sa_handler = onStopRequest;
  sigaction(SIGUSR1, &sa, nullptr);
  return g_stop;
}

}  // namespace modsynth::cli
