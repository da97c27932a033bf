#include "harness/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "harness/errors.h"

namespace salsa::harness {

OutputLock::OutputLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kOutputLockFile;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw EnvironmentError(file.string() + ": cannot open the output folder's lock (" +
                           std::strerror(errno) + ")");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw EnvironmentError(
          dir.string() +
          ": another salsa command is writing this folder; wait for it to finish or "
          "choose another --out");
    }
    throw EnvironmentError(file.string() + ": cannot lock the output folder (" +
                           std::strerror(err) + ")");
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace salsa::harness
