// Ctrl-C handling: SIGINT, SIGTERM and SIGHUP set a flag; long commands poll
// Interrupted() between ticks, stages and files and throw InterruptedError,
// which main turns into exit code 128 + the signal's number (130, 143, 129)
// with nothing half-written (every file is written atomically). A second
// signal while the first is being handled, a quarter of a second or more
// after it, exits at once with 128 + its number (a temporary *.tmp.* file may
// then be left; the next run into that folder removes it); copies closer
// together (`timeout` signals the command, then its process group) count once.
#pragma once

#include <stdexcept>

namespace salsa::harness {

class InterruptedError : public std::runtime_error {
 public:
  InterruptedError() : std::runtime_error("interrupted") {}
};

void InstallInterruptHandler();  // SIGINT, SIGTERM and SIGHUP set the flag
bool Interrupted();
// 128 + the number of the first signal received; 130 (SIGINT's) when none was
// (an InterruptedError raised because a child process was interrupted).
int InterruptExitCode();
inline void ThrowIfInterrupted() {
  if (Interrupted()) throw InterruptedError();
}

}  // namespace salsa::harness
