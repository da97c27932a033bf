// A tmpfs mounted for the length of a test: a tiny one is a full disk, a
// read-only one an unwritable folder (root ignores chmod). Needs the right to
// mount (root); ok() is false otherwise and the test skips.
#pragma once

#include <filesystem>
#include <string>

namespace salsa::harness::testing {

class Tmpfs {
 public:
  // options: mount -o, e.g. "size=64k" or "size=64k,ro".
  Tmpfs(std::filesystem::path where, const std::string& options);
  ~Tmpfs();
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;
  bool ok() const { return ok_; }
  const std::filesystem::path& path() const { return where_; }

 private:
  std::filesystem::path where_;
  bool ok_ = false;
};

// Every path under `dir` whose name holds ".tmp" (a temporary file left behind).
std::string TemporaryFilesUnder(const std::filesystem::path& dir);

}  // namespace salsa::harness::testing
