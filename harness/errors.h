// The harness's two kinds of user-facing failure, each with its exit code
// (DESIGN.md): bad input or usage (2) and a failed environment (3). A command
// stopped by SIGINT, SIGTERM or SIGHUP exits 128 + the signal's number (130,
// 143, 129), as a shell reports a process the signal killed.
#pragma once

#include <stdexcept>
#include <string>

namespace salsa::harness {

inline constexpr int kExitPassed = 0;
inline constexpr int kExitThresholdMissed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitEnvironment = 3;
inline constexpr int kExitInterrupted = 130;  // SIGINT; SIGTERM gives 143, SIGHUP 129
inline constexpr int kExitInternal = 4;

// Whether a salsa process's exit code says a signal stopped it (SIGINT,
// SIGTERM or SIGHUP: 130, 143, 129).
inline constexpr bool IsInterruptExit(int code) { return code == 130 || code == 143 || code == 129; }

// Bad input: a file, a key, a value. The message is one line naming them.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The environment failed (no EGL display, an unwritable folder), with the reason.
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace salsa::harness
