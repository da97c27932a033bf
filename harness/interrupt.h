// Ctrl-C handling: long commands poll Interrupted() between ticks and throw
// InterruptedError, which main turns into exit code 130 with nothing
// half-written (every file is written atomically).
#pragma once

#include <stdexcept>

namespace salsa::harness {

class InterruptedError : public std::runtime_error {
 public:
  InterruptedError() : std::runtime_error("interrupted") {}
};

void InstallInterruptHandler();  // SIGINT and SIGTERM set the flag
bool Interrupted();
inline void ThrowIfInterrupted() {
  if (Interrupted()) throw InterruptedError();
}

}  // namespace salsa::harness
