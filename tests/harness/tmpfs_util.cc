#include "tests/harness/tmpfs_util.h"

#include "tests/harness/cli_test_util.h"

namespace salsa::harness::testing {

Tmpfs::Tmpfs(std::filesystem::path where, const std::string& options) : where_(std::move(where)) {
  std::filesystem::create_directories(where_);
  ok_ = RunShell("mount -t tmpfs -o " + options + " tmpfs '" + where_.string() + "' 2>&1")
            .exit_code == 0;
}

Tmpfs::~Tmpfs() {
  if (ok_) RunShell("umount '" + where_.string() + "' 2>&1");
}

std::string TemporaryFilesUnder(const std::filesystem::path& dir) {
  std::string found;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos)
      found += e.path().string() + " ";
  }
  return found;
}

}  // namespace salsa::harness::testing
