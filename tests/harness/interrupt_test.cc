// Ctrl-C during `salsa run`: exit code 130, no half-written file, no report.
#include <gtest/gtest.h>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

TEST(Interrupt, RunStopsWith130AndLeavesNoHalfWrittenFile) {
  testing::TempDir dir;
  // SIGINT after 6 s: the world is loaded and the run is under way.
  const auto r = testing::RunSalsaWithPrefix(
      "timeout --preserve-status -s INT 6",
      "run " SALSA_SOURCE_DIR "/scenes/three_rooms/loop.yaml --out out", dir.path());
  EXPECT_EQ(r.exit_code, 130) << r.out;
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/report.json"));
  if (std::filesystem::exists(dir / "out")) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "out")) {
      EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
  }
}

}  // namespace
}  // namespace salsa::harness
