// One command at a time writes an output folder: a second command into a
// folder another holds is refused (exit 3, naming it) and changes nothing there.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::RunShell;
using testing::TempDir;

const std::string kScenario =
    testing::BoxRoomScenario("  - [1.5, 1.0]\n", "camera: {width_px: 160, height_px: 120}\n");

TEST(OutputLock, ASecondCommandIntoAFolderInUseIsRefusedAndTouchesNothing) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", kScenario);
  ASSERT_EQ(RunSalsa("render s.yaml --at 1,1,0 --out out", dir.path()).exit_code, 0);
  std::ifstream before_in(dir / "out/render.json");
  const std::string before((std::istreambuf_iterator<char>(before_in)), {});
  // Another holder of the folder's lock (as a running salsa would hold it) for 30 s.
  const std::string lock = (dir / "out/.salsa-lock").string();
  const std::string pid_file = (dir / "holder.pid").string();
  ASSERT_EQ(RunShell("flock -n '" + lock + "' sh -c 'echo $$ > " + pid_file +
                     "; exec sleep 30' >/dev/null 2>&1 & "
                     "for i in $(seq 100); do [ -s '" +
                     pid_file + "' ] && exit 0; sleep 0.05; done; exit 1")
                .exit_code,
            0);
  for (const char* cmd :
       {"run s.yaml --out out", "render s.yaml --at 1,1,0 --out out", "record s.yaml --out out"}) {
    const auto r = RunSalsa(cmd, dir.path());
    EXPECT_EQ(r.exit_code, 3) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("another salsa command is writing this folder"), std::string::npos)
        << r.out;
  }
  std::ifstream after_in(dir / "out/render.json");
  const std::string after((std::istreambuf_iterator<char>(after_in)), {});
  EXPECT_EQ(before, after);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/left.png"));
  // The holder ends: the lock is released with it, and the next command goes ahead.
  RunShell("kill $(cat '" + pid_file + "'); sleep 0.3");
  EXPECT_EQ(RunSalsa("render s.yaml --at 1,1,0 --out out", dir.path()).exit_code, 0);
}

}  // namespace
}  // namespace salsa::harness
