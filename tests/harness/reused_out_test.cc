// A reused --out folder holds the last command's outputs only: what an earlier
// run wrote there (other detection frames, loop-closure images, a report) is
// gone, files salsa did not write stay, and an interrupted run leaves no
// earlier report.json to be taken for its own.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "harness/io/detect_outputs.h"
#include "harness/output_lock.h"
#include "harness/output_manifest.h"
#include "harness/run_outputs.h"
#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::TempDir;

std::set<std::string> FilesUnder(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(fs::relative(e.path(), dir).generic_string() + (e.is_directory() ? "/" : ""));
  }
  return out;
}

TEST(ReusedOut, ASecondRunHoldsExactlyItsOwnOutputsAndTheUsersFiles) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  // A longer path: other frames get detection panels.
  dir.Write("long.yaml", testing::QuickBoxScenario("room.xml", "  - [1.0, 3.0]\n  - [1.0, 1.5]\n"));
  dir.Write("s.yaml", testing::QuickBoxScenario());
  ASSERT_EQ(RunSalsa("run long.yaml --out out/", dir.path()).exit_code,
            0);  // the same folder, spelt otherwise
  const auto first = FilesUnder(dir / "out");
  dir.Write("out/notes.txt", "mine\n");
  dir.Write("out/detection/mine.txt", "mine too\n");
  ASSERT_EQ(RunSalsa("run s.yaml --out out", dir.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("run s.yaml --out fresh", dir.path()).exit_code, 0);
  std::set<std::string> expected = FilesUnder(dir / "fresh");
  expected.insert({"notes.txt", "detection/mine.txt"});
  const auto reused = FilesUnder(dir / "out");
  EXPECT_EQ(reused, expected);
  EXPECT_NE(first, FilesUnder(dir / "fresh")) << "the two runs should write different files";
}

TEST(ReusedOut, AnInterruptedRunLeavesNoEarlierReport) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  ASSERT_EQ(RunSalsa("run s.yaml --out out", dir.path()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out/report.json"));
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s INT 3",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  ASSERT_EQ(r.exit_code, 130) << r.out;
  for (const char* f : {"report.json", "junit.xml", "truth.tum", "map.png", "index.html"}) {
    EXPECT_FALSE(fs::exists(dir / "out" / f)) << f;
  }
}

// A folder written before salsa kept a record of its outputs: the fixed names
// (report.json, ...) are cleared all the same.
TEST(ReusedOut, AFolderWithoutARecordLosesTheFixedNamesOnly) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  dir.Write("out/report.json", "{\"passed\": true}\n");
  dir.Write("out/mine.json", "{}\n");
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s INT 3",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  ASSERT_EQ(r.exit_code, 130) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out/report.json"));
  EXPECT_TRUE(fs::exists(dir / "out/mine.json"));
}

// The lists of fixed names cover what the commands write at the top level.
TEST(ReusedOut, TheFixedNamesListEveryTopLevelOutput) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  testing::WriteTestImage(dir / "img.png", 320, 240);
  ASSERT_EQ(RunSalsa("run s.yaml --out run", dir.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("detect img.png --out detect", dir.path()).exit_code, 0);
  const std::set<std::string> run_names(RunOutputNames().begin(), RunOutputNames().end());
  for (const auto& e : fs::directory_iterator(dir / "run")) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() || name == kOutputManifest || name == kOutputLockFile) continue;
    EXPECT_TRUE(run_names.count(name)) << name << " is missing from RunOutputNames()";
  }
  std::set<std::string> detect_names(DetectOutputNames().begin(), DetectOutputNames().end());
  detect_names.insert(kOutputManifest);
  detect_names.insert(kOutputLockFile);
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(dir / "detect"))
    written.insert(e.path().filename().string());
  EXPECT_EQ(written, detect_names);
}

}  // namespace
}  // namespace salsa::harness
