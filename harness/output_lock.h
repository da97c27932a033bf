// OutputLock: one command at a time writes a command's output folder. Two runs
// into one --out would remove and overwrite each other's files (a reused folder
// is first cleared of the previous outputs, output_manifest.h), so the second
// is refused: an advisory flock(2) on DIR/.salsa-lock, held for the life of the
// lock and released by the kernel when the process ends, however it ends.
#pragma once

#include <filesystem>

namespace salsa::harness {

inline constexpr const char* kOutputLockFile =
    ".salsa-lock";  // in the folder; never removed (flock)

class OutputLock {
 public:
  // Throws EnvironmentError naming the folder when another process holds it
  // (or the lock file cannot be opened).
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace salsa::harness
