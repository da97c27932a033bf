// The harness's two kinds of user-facing failure, each with its exit code
// (DESIGN.md): bad input or usage (2) and a failed environment (3).
#pragma once

#include <stdexcept>
#include <string>

namespace salsa::harness {

inline constexpr int kExitPassed = 0;
inline constexpr int kExitThresholdMissed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitEnvironment = 3;
inline constexpr int kExitInterrupted = 130;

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
