// A sweep's trial stopped by SIGTERM (exit 143) or SIGHUP (129) stops the
// sweep as Ctrl-C does (130): it is not recorded as a failed trial.
#include <gtest/gtest.h>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

void ExpectTrialSignalStopsTheSweep(const std::string& signal) {
  testing::TempDir dir;
  dir.Write("spec.yaml",
            "scenarios: [" SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml]\nseeds: 1-1\n");
  // The trial (the sweep's child) is signalled 2 s into its half-minute run.
  const auto r = testing::RunShell("cd '" + dir.path().string() +
                                   "' && (CI=1 '" SALSA_BINARY_DIR
                                   "/harness/salsa' sweep spec.yaml --out sw & p=$!; "
                                   "until c=$(pgrep -P $p); do sleep 0.05; done; sleep 2; kill -" +
                                   signal + " $c; wait $p) 2>&1");
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("salsa: interrupted; "), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir / "sw/trials")) << r.out;
  for (const auto& e : fs::directory_iterator(dir / "sw/trials")) {
    ADD_FAILURE() << "left in trials/: " << e.path().filename() << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "sw/summary.json"));
}

TEST(SweepInterrupt, ATrialStoppedBySigtermStopsTheSweep) {
  ExpectTrialSignalStopsTheSweep("TERM");
}

TEST(SweepInterrupt, ATrialStoppedBySighupStopsTheSweep) {
  ExpectTrialSignalStopsTheSweep("HUP");
}

}  // namespace
}  // namespace salsa::harness
