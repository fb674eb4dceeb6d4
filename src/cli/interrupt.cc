#include "interrupt.h"

#include <csignal>

namespace mm::cli {
namespace {

// Only lock-free atomics may be touched in a signal handler.
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag must be lock-free");

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

// Async-signal-safe: stores, and sigaction (on POSIX's list of safe functions).
void OnSignal(int signo) {
  if (g_signal == 0) g_signal = signo;
  g_stop.store(true);
  struct sigaction dfl = {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(SIGINT, &dfl, nullptr);
  sigaction(SIGTERM, &dfl, nullptr);
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file writes and waitpid in the runs go on until the tick's end
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<bool>* StopFlag() { return &g_stop; }
bool Interrupted() { return g_stop.load(); }
int StopSignal() { return g_signal; }
const char* StopSignalName() {
  return g_signal == SIGINT ? "SIGINT" : g_signal == SIGTERM ? "SIGTERM" : "a signal";
}
int InterruptExitCode() { return 128 + (g_signal != 0 ? static_cast<int>(g_signal) : SIGTERM); }

}  // namespace mm::cli
