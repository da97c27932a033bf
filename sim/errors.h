// salsa's two kinds of user-facing error, defined once for every layer above
// core (harness/errors.h maps them to exit codes 2 and 3; docs/DESIGN.md).
#pragma once

#include <stdexcept>
#include <string>

namespace salsa::sim {

// Bad input a user can fix: a missing or malformed scene file, a MuJoCo compile
// error (MuJoCo's own message is passed on), an invalid option value. The
// message names the file, the key or the value. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// The environment failed: no EGL display or context, OpenGL could not be
// loaded, a file could not be written. The message names what failed (for EGL,
// what was tried). The CLI maps it to exit code 3.
class EnvironmentError : public std::runtime_error {
 public:
  explicit EnvironmentError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace salsa::sim
