// salsa's error taxonomy and its exit codes (docs/DESIGN.md, "Exit codes"):
// bad input or usage (InputError, 2) and a failed environment
// (EnvironmentError, 3), each defined once in sim/errors.h, the lowest layer
// that raises them (core raises neither: it reports bad options through
// Validate() and guards its invariants with asserts). A command stopped by
// SIGINT, SIGTERM or SIGHUP exits 128 + the signal's number (130, 143, 129),
// as a shell reports a process the signal killed; anything else that escapes a
// command is a bug: "internal error", 4.
#pragma once

#include "sim/errors.h"

namespace salsa::harness {

inline constexpr int kExitPassed = 0;
inline constexpr int kExitThresholdMissed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitEnvironment = 3;
inline constexpr int kExitInterrupted = 130;  // SIGINT; SIGTERM gives 143, SIGHUP 129
inline constexpr int kExitInternal = 4;

// Whether a salsa process's exit code says a signal stopped it (SIGINT,
// SIGTERM or SIGHUP: 130, 143, 129).
inline constexpr bool IsInterruptExit(int code) {
  return code == 130 || code == 143 || code == 129;
}

// Bad input: a file, a key, a value. The message is one line naming them.
using InputError = sim::InputError;
// The environment failed (no EGL display, an unwritable folder, a full disk),
// naming what failed.
using EnvironmentError = sim::EnvironmentError;

}  // namespace salsa::harness
