#include "harness/interrupt.h"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

// Lock-free atomics: safe in a signal handler, on whichever thread it runs.
std::atomic<int> g_signal{0};
std::atomic<std::int64_t> g_first_ns{0};
static_assert(std::atomic<int>::is_always_lock_free &&
              std::atomic<std::int64_t>::is_always_lock_free);

// `timeout` sends its signal to the command and then to its process group,
// and a terminal's Ctrl-C reaches a sweep's trials beside the sweep's own
// SIGINT: copies that close together are one request to stop.
constexpr std::int64_t kRepeatWindowNs = 250'000'000;

std::int64_t NowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);                                          // async-signal-safe
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec + 1;  // never 0
}

// Only async-signal-safe calls here: clock_gettime, write(2) and _exit(2).
extern "C" void OnSignal(int sig) {
  const std::int64_t now = NowNs();
  std::int64_t first = 0;
  if (g_first_ns.compare_exchange_strong(first, now)) {
    g_signal = sig;
    return;
  }
  if (now - first < kRepeatWindowNs) return;
  static const char kMessage[] = "\nsalsa: interrupted again; exiting at once\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(128 + sig);
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write under way is not cut short by EINTR
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

bool Interrupted() {
  return g_first_ns != 0;
}

int InterruptExitCode() {
  const int sig = g_signal;
  return sig != 0 ? 128 + sig : kExitInterrupted;
}

}  // namespace salsa::harness
