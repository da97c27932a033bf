// The README's commands, run as a new user would, so the README cannot drift
// from the build again. Every command line in a fenced block of README.md
// (a line starting with `make ` or `build/harness/salsa `) says in its comment
// how it exits (`# exit N: ...`); the commands of "Running by hand" run for
// real, in order, in a fresh folder laid out like the checkout (`build/` is
// this build, `scenes/` and `assets/` the source tree's), with the paths as
// written. Two long ones get a one-waypoint path (`record` and `detect-eval`
// of the loop exit 0 whatever the path). The quick start's `make run` is
// checked to run exactly the first by-hand command with the executable the
// build produced; `.ci/run` runs `make run` itself on a fresh clone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

struct ShownCommand {
  std::string section;     // the "## ..." heading above the block
  std::string command;     // without its comment
  int expected_exit = -1;  // from "# exit N"; -1 when the comment does not say
};

std::string ReadReadme() {
  std::ifstream in(fs::path(SALSA_SOURCE_DIR) / "README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<ShownCommand> ShownCommands(const std::string& readme) {
  std::vector<ShownCommand> out;
  std::istringstream in(readme);
  std::string line, section;
  bool in_block = false;
  const std::regex exit_re(R"(\bexit (\d+))");
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      continue;
    }
    if (!in_block) {
      if (line.rfind("## ", 0) == 0) section = Trim(line.substr(3));
      continue;
    }
    const std::string t = Trim(line);
    if (t.rfind("make ", 0) != 0 && t.rfind("build/harness/salsa ", 0) != 0) continue;
    ShownCommand c;
    c.section = section;
    const auto hash = t.find(" #");
    c.command = Trim(t.substr(0, hash));
    if (hash != std::string::npos) {
      std::smatch m;
      const std::string comment = t.substr(hash);
      if (std::regex_search(comment, m, exit_re)) c.expected_exit = std::stoi(m[1]);
    }
    out.push_back(c);
  }
  return out;
}

std::vector<ShownCommand> InSection(const std::vector<ShownCommand>& all,
                                    const std::string& section) {
  std::vector<ShownCommand> out;
  for (const auto& c : all) {
    if (c.section == section) out.push_back(c);
  }
  return out;
}

testing::CommandResult Shell(const std::string& command, const fs::path& cwd) {
  return testing::RunShell("cd '" + cwd.string() + "' && CI=1 " + command + " 2>&1");
}

TEST(Readme, EveryCommandShownSaysHowItExits) {
  const auto all = ShownCommands(ReadReadme());
  ASSERT_GE(all.size(), 8u) << "README.md lost its command blocks";
  for (const auto& c : all) {
    EXPECT_GE(c.expected_exit, 0) << "README.md (" << c.section << "): `" << c.command
                                  << "` has no '# exit N' comment";
  }
}

TEST(Readme, QuickStartIsMakeRunAndMakeTest) {
  const auto quick = InSection(ShownCommands(ReadReadme()), "Quick start");
  ASSERT_EQ(quick.size(), 2u);
  EXPECT_EQ(quick[0].command, "make run");
  EXPECT_EQ(quick[1].command, "make test");
}

// `make run` runs the first by-hand command, with the executable this build
// produced (the Makefile's one SALSA definition).
TEST(Readme, MakeRunRunsTheFirstByHandCommandWithTheBuiltExecutable) {
  const auto by_hand = InSection(ShownCommands(ReadReadme()), "Running by hand");
  ASSERT_FALSE(by_hand.empty());
  const std::string bin = SALSA_BINARY_DIR;
  // Under `make test` the environment carries make's own variables; a clean
  // sub-make prints only its commands.
  const std::string make = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -n ";
  const auto r = Shell(make + "run BUILD='" + bin + "'", SALSA_SOURCE_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string last;
  std::istringstream in(r.out);
  for (std::string l; std::getline(in, l);) {
    if (!Trim(l).empty() && Trim(l).rfind("make", 0) != 0) last = Trim(l);
  }
  std::string expected = by_hand[0].command;
  expected.replace(0, std::string("build").size(), bin);
  EXPECT_EQ(last, expected) << r.out;
  const std::string exe = last.substr(0, last.find(' '));
  EXPECT_TRUE(fs::is_regular_file(exe)) << exe << " does not exist: `make run` would fail";
  EXPECT_EQ(exe, bin + "/harness/salsa");

  const auto t = Shell(make + "test BUILD='" + bin + "'", SALSA_SOURCE_DIR);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_NE(t.out.find("ctest"), std::string::npos) << t.out;
}

TEST(Readme, RunningByHandCommandsExitAsDocumented) {
  const auto by_hand = InSection(ShownCommands(ReadReadme()), "Running by hand");
  ASSERT_GE(by_hand.size(), 6u);
  testing::TempDir dir;
  const fs::path src = SALSA_SOURCE_DIR;
  fs::create_directory_symlink(SALSA_BINARY_DIR, dir / "build");
  fs::create_directory_symlink(src / "scenes", dir / "scenes");
  fs::create_directory_symlink(src / "assets", dir / "assets");
  for (const auto& c : by_hand) {
    std::string command = c.command;
    const bool long_run = command.find(" record ") != std::string::npos ||
                          command.find(" detect-eval ") != std::string::npos;
    if (long_run) command += " --set 'path=[[2.5,1.4]]'";
    // The replay reads that shortened recording, which the loop's thresholds
    // are not for (a full recording replays with the full run's numbers: exit 0).
    if (command.find(" replay ") != std::string::npos) command += " --set 'thresholds={}'";
    SCOPED_TRACE(command);
    const auto r = Shell(command, dir.path());
    EXPECT_EQ(r.exit_code, c.expected_exit) << r.out;
  }
  // What the by-hand block says it writes.
  for (const char* f : {"runs/loop/report.json", "runs/render/left.png",
                        "runs/detect/features.json", "runs/loop-dataset/index.json",
                        "runs/loop-replay/report.json", "runs/detect-eval/detection_report.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
}

}  // namespace
}  // namespace salsa::harness
