// Environment failures through the real binary: an --out that cannot be
// created (a file in the way, a read-only file system) or a disk that fills up
// while run or detect writes is exit 3 with a message naming the path, no
// temporary file left and no earlier report.json left to be taken for this run's.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"
#include "tests/harness/tmpfs_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::TempDir;
using testing::Tmpfs;

#define SKIP_UNLESS_MOUNTED(m) \
  if (!(m).ok()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)"

void ExpectEnvironmentFailure(const testing::CommandResult& r, const fs::path& named) {
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("salsa: environment: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(named.string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

TEST(CliEnvironment, RunIntoAFullDiskExits3AndLeavesNoEarlierReport) {
  TempDir dir;
  Tmpfs full(dir / "full", "size=64k");
  SKIP_UNLESS_MOUNTED(full);
  testing::WriteQuickBoxRun(dir.path());
  ASSERT_EQ(RunSalsa("run s.yaml --out prev", dir.path()).exit_code, 0);
  // The previous run's report and record of its outputs, and a file of the user's.
  fs::copy_file(dir / "prev/report.json", dir / "full/report.json");
  fs::copy_file(dir / "prev/.salsa-outputs", dir / "full/.salsa-outputs");
  std::ofstream(dir / "full/notes.txt") << "mine\n";
  const auto r = RunSalsa("run s.yaml --out full", dir.path());
  ExpectEnvironmentFailure(r, "full/");
  EXPECT_FALSE(fs::exists(dir / "full/report.json")) << "the earlier run's report is still there";
  EXPECT_TRUE(fs::exists(dir / "full/notes.txt"));
  EXPECT_EQ(testing::TemporaryFilesUnder(dir / "full"), "");
}

TEST(CliEnvironment, DetectIntoAFullDiskExits3) {
  TempDir dir;
  testing::WriteTestImage(dir / "img.png", 320, 240);
  Tmpfs full(dir / "full", "size=64k");
  SKIP_UNLESS_MOUNTED(full);
  const auto r = RunSalsa("detect img.png --out full", dir.path());
  ExpectEnvironmentFailure(r, "full/");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir / "full/features.json"));
  EXPECT_EQ(testing::TemporaryFilesUnder(dir / "full"), "");
}

TEST(CliEnvironment, OutOnAReadOnlyFileSystemExits3) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  testing::WriteTestImage(dir / "img.png", 320, 240);
  Tmpfs ro(dir / "ro", "size=64k,ro");
  SKIP_UNLESS_MOUNTED(ro);
  ExpectEnvironmentFailure(RunSalsa("run s.yaml --out ro/out", dir.path()), "ro/out");
  ExpectEnvironmentFailure(RunSalsa("detect img.png --out ro/out", dir.path()), "ro/out");
  ExpectEnvironmentFailure(RunSalsa("render s.yaml --at 1,1,0 --out ro/out", dir.path()), "ro/out");
}

TEST(CliEnvironment, OutThatIsAFileExits3) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  testing::WriteTestImage(dir / "img.png", 320, 240);
  dir.Write("afile", "not a folder\n");
  ExpectEnvironmentFailure(RunSalsa("run s.yaml --out afile", dir.path()), "afile");
  ExpectEnvironmentFailure(RunSalsa("detect img.png --out afile", dir.path()), "afile");
  ExpectEnvironmentFailure(RunSalsa("detect img.png --out afile/sub", dir.path()), "afile/sub");
  std::ifstream in(dir / "afile");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "not a folder");
}

}  // namespace
}  // namespace salsa::harness
