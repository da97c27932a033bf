// RemovePreviousOutputs removes what the manifest lists and the fixed names,
// and nothing else: not a path outside the folder, not an input, not a folder
// that still holds a file of the user's.
#include "harness/output_manifest.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

TEST(OutputManifest, RemovesTheListedFilesOnly) {
  testing::TempDir dir;
  for (const char* f : {"out/a.png", "out/sub/b.png", "out/sub/b.png.tmp.12.0", "out/deep/c/d.txt",
                        "out/keep/e.png", "out/keep/mine.txt", "out/report.json", "out/input.yaml",
                        "out/mine.txt", "outside.txt"}) {
    dir.Write(f, "x");
  }
  {
    OutputManifest m(dir / "out");
    for (const char* f : {"a.png", "sub/b.png", "deep/c/d.txt", "keep/e.png", "input.yaml",
                          "../outside.txt", "/etc/hostname", "sub", "missing.png"}) {
      m.Add(f);
    }
  }
  RemovePreviousOutputs(dir / "out", {"report.json"}, {dir / "out/input.yaml"});
  for (const char* gone : {"out/a.png", "out/sub", "out/deep", "out/keep/e.png", "out/report.json",
                           "out/.salsa-outputs"}) {
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  }
  for (const char* kept : {"out/keep/mine.txt", "out/input.yaml", "out/mine.txt", "outside.txt"}) {
    EXPECT_TRUE(fs::exists(dir / kept)) << kept;
  }
  EXPECT_TRUE(fs::exists("/etc/hostname"));
}

TEST(OutputManifest, AMissingFolderIsNothingToRemove) {
  testing::TempDir dir;
  EXPECT_NO_THROW(RemovePreviousOutputs(dir / "none", {"report.json"}, {}));
  EXPECT_FALSE(fs::exists(dir / "none"));
}

}  // namespace
}  // namespace salsa::harness
