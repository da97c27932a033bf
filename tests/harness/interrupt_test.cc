// Ctrl-C, SIGTERM and SIGHUP during `salsa run` and `salsa detect`: exit code
// 128 + the signal's number, no half-written file, no report; a second signal
// exits at once.
#include <gtest/gtest.h>

#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"
#include "tests/harness/tmpfs_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

void ExpectStoppedCleanly(const testing::CommandResult& r, int code, const fs::path& out) {
  EXPECT_EQ(r.exit_code, code) << r.out;
  EXPECT_NE(r.out.find("salsa: interrupted; "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "report.json"));
  EXPECT_EQ(testing::TemporaryFilesUnder(out), "");
}

TEST(Interrupt, RunStopsWith130AndLeavesNoHalfWrittenFile) {
  testing::TempDir dir;
  // SIGINT after 6 s: the world is loaded and the run is under way.
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s INT 6",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  ExpectStoppedCleanly(r, 130, dir / "out");
}

// The loop takes half a minute: a signal after 3 s finds it loading or driving.
TEST(Interrupt, SigtermStopsARunWith143) {
  testing::TempDir dir;
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s TERM 3",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  ExpectStoppedCleanly(r, 143, dir / "out");
}

TEST(Interrupt, SighupStopsARunWith129) {
  testing::TempDir dir;
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s HUP 3",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  ExpectStoppedCleanly(r, 129, dir / "out");
}

// Runs `salsa <args>` in dir at the lowest priority and, the moment `trigger`
// (a path relative to dir) appears, freezes it, sends `signal` and lets it go on.
testing::CommandResult SignalWhenWritten(const fs::path& dir, const std::string& args,
                                         const std::string& trigger, const std::string& signal) {
  return testing::RunShell(
      "cd '" + dir.string() + "' && (CI=1 nice -n 19 '" SALSA_BINARY_DIR "/harness/salsa' " + args +
      " & p=$!; while [ ! -e '" + trigger +
      "' ] && kill -0 $p 2>/dev/null; do sleep 0.002; done; kill -STOP $p; kill -" + signal +
      " $p; kill -CONT $p; wait $p) 2>&1");
}

// detect stops between its figures: a signal once the first stage picture is
// written leaves the last ones (and features.json, written last) unwritten.
TEST(Interrupt, DetectStopsBetweenItsFiguresWith130) {
  testing::TempDir dir;
  testing::WriteTestImage(dir / "img.png", 1200, 900);
  const auto r =
      SignalWhenWritten(dir.path(), "detect img.png --out out", "out/fig03_hsv_h.png", "INT");
  ExpectStoppedCleanly(r, 130, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out/fig02_candidates.png"));
  EXPECT_FALSE(fs::exists(dir / "out/fig16_panel.png"));
  EXPECT_FALSE(fs::exists(dir / "out/features.json"));
}

// A signal while a run writes its outputs (after the simulation: truth.tum is
// the first) stops it before the report.
TEST(Interrupt, RunStopsWhileWritingItsOutputs) {
  testing::TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  const auto r = SignalWhenWritten(dir.path(), "run s.yaml --out out", "out/truth.tum", "TERM");
  ExpectStoppedCleanly(r, 143, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out/truth.tum"));
  EXPECT_FALSE(fs::exists(dir / "out/junit.xml"));
}

// The first signal lands while the detector works on a large image (nothing
// polls inside it); the second, 0.6 s later, exits at once, from the handler.
TEST(Interrupt, SecondSignalExitsAtOnce) {
  testing::TempDir dir;
  testing::WriteTestImage(dir / "big.png", 4000, 4000);
  const auto r =
      testing::RunShell("cd '" + dir.path().string() +
                        "' && (CI=1 '" SALSA_BINARY_DIR
                        "/harness/salsa' detect big.png --out out & p=$!; sleep 1.5; kill -INT $p; "
                        "sleep 0.6; kill -INT $p; wait $p) 2>&1");
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("salsa: interrupted again; exiting at once"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("salsa: interrupted; "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out/features.json"));
}

// `timeout` signals the command and then its process group; a terminal's
// Ctrl-C reaches a sweep's trials beside the sweep's own SIGINT: two signals
// sent together are one request to stop, not the second that exits at once.
TEST(Interrupt, TwoSignalsSentTogetherStopCleanly) {
  testing::TempDir dir;
  const auto r =
      testing::RunShell("cd '" + dir.path().string() +
                        "' && (CI=1 '" SALSA_BINARY_DIR "/harness/salsa' run " SALSA_SOURCE_DIR
                        "/scenes/three_rooms/loop.yaml --out out & p=$!; sleep 2; kill -TERM $p; "
                        "kill -HUP $p; wait $p) 2>&1");
  EXPECT_TRUE(r.exit_code == 143 || r.exit_code == 129) << r.out;
  EXPECT_NE(r.out.find("salsa: interrupted; "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("interrupted again"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out/report.json"));
}

}  // namespace
}  // namespace salsa::harness
