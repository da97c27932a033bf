// Helpers for tests that run the real `salsa` binary in a temporary folder.
#pragma once

#include <filesystem>
#include <string>

namespace salsa::harness::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Runs a shell command line; `out` is what it printed on stdout (append
// 2>&1 to the command for stderr too).
CommandResult RunShell(const std::string& command);

// Runs `salsa <args>` (args already shell-quoted) with CI=1, in `cwd`.
CommandResult RunSalsa(const std::string& args, const std::filesystem::path& cwd);
// The same with a command prefix, e.g. "timeout -s INT 5".
CommandResult RunSalsaWithPrefix(const std::string& prefix, const std::string& args,
                                 const std::filesystem::path& cwd);

// A file's bytes ("" when it cannot be read), and writing them (replacing it).
std::string Slurp(const std::filesystem::path& file);
void Spit(const std::filesystem::path& file, const std::string& bytes);

// A fresh empty folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  void Write(const std::string& name, const std::string& contents) const;

 private:
  std::filesystem::path path_;
};

// A 4 m x 4 m walled box room with one poster (feature_poster) and a pillar,
// as MJCF text.
std::string BoxRoomScene(bool with_feature = true);

// A scenario of BoxRoomScene() saved beside it as room.xml: seed 3, the robot
// at (1, 1) heading 0, then `path` (YAML list items), then `extra` (more
// top-level keys: camera, thresholds, ...). It starts "scene: room.xml\n".
inline constexpr const char* kBoxRoomPath = "  - [3.0, 1.0]\n  - [3.0, 3.0]\n";
std::string BoxRoomScenario(const std::string& path = kBoxRoomPath, const std::string& extra = "");

}  // namespace salsa::harness::testing
