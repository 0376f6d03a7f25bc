#include "signals.hpp"

#include <signal.h>
#include <unistd.h>

namespace modsynth::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int sig) {
  if (g_stop.exchange(true)) _exit(128 + sig);  // the second signal: at once (async-signal-safe)
}

}  // namespace

const std::atomic<bool>& installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  return g_stop;
}

}  // namespace modsynth::cli
