#include "harness/interrupt.h"

#include <unistd.h>

#include <csignal>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

volatile std::sig_atomic_t g_signal = 0;

// Only async-signal-safe calls here: write(2) and _exit(2).
extern "C" void OnSignal(int sig) {
  if (g_signal != 0) {
    static const char kMessage[] = "\nsalsa: interrupted again; exiting at once\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    ::_exit(128 + sig);
  }
  g_signal = sig;
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write under way is not cut short by EINTR
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

bool Interrupted() { return g_signal != 0; }

int InterruptExitCode() { return g_signal != 0 ? 128 + g_signal : kExitInterrupted; }

}  // namespace salsa::harness
