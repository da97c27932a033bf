// `--out ""` is a usage error for every command that takes --out: exit 2, one
// line, nothing written (an empty folder name is not the current folder).
#include <gtest/gtest.h>

#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::TempDir;

TEST(CliUsage, EmptyOutIsAUsageErrorForEveryCommand) {
  TempDir dir;
  testing::WriteQuickBoxRun(dir.path());
  testing::WriteTestImage(dir / "img.png", 64, 64);
  for (const std::string args : {"run s.yaml", "record s.yaml", "render s.yaml --at 1,1,0",
                                 "detect-eval s.yaml", "detect img.png", "generate --seed 1",
                                 "sweep s.yaml", "sweep plan s.yaml", "sweep compare a b"}) {
    const auto r = RunSalsa(args + " --out ''", dir.path());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find("--out: must not be empty"), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
}

}  // namespace
}  // namespace salsa::harness
