// salsa never writes an output over one of its inputs: a scenario, scene or
// image that has an output's name in the --out folder is exit 2 naming it, and
// the file is unchanged.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::TempDir;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void ExpectRefused(const testing::CommandResult& r, const std::string& file) {
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("would overwrite"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(CliInputOverwrite, ScenarioNamedLikeARunOutputInItsOwnFolder) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  const std::string scenario = testing::QuickBoxScenario();
  dir.Write("map_online.yaml", scenario);
  ExpectRefused(RunSalsa("run map_online.yaml --out .", dir.path()), "map_online.yaml");
  EXPECT_EQ(Read(dir / "map_online.yaml"), scenario);
  EXPECT_FALSE(fs::exists(dir / "report.json"));
  // The same folder by another name.
  ExpectRefused(RunSalsa("run map_online.yaml --out " + dir.path().string() + "/", dir.path()),
                "map_online.yaml");
  EXPECT_EQ(Read(dir / "map_online.yaml"), scenario);
}

TEST(CliInputOverwrite, SceneNamedLikeAnOutput) {
  TempDir dir;
  dir.Write("junit.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", testing::QuickBoxScenario("junit.xml"));
  ExpectRefused(RunSalsa("run s.yaml --out .", dir.path()), "junit.xml");
  EXPECT_EQ(Read(dir / "junit.xml"), testing::BoxRoomScene());
  dir.Write("truth_grid.yaml", testing::QuickBoxScenario("junit.xml"));
  ExpectRefused(RunSalsa("render truth_grid.yaml --at 1,1,0 --out .", dir.path()),
                "truth_grid.yaml");
}

TEST(CliInputOverwrite, DetectImageNamedLikeAFigure) {
  TempDir dir;
  fs::create_directories(dir / "out");
  testing::WriteTestImage(dir / "out/fig14_saliency.png", 320, 240);
  const std::string before = Read(dir / "out/fig14_saliency.png");
  ExpectRefused(RunSalsa("detect out/fig14_saliency.png --out out", dir.path()),
                "fig14_saliency.png");
  EXPECT_EQ(Read(dir / "out/fig14_saliency.png"), before);
  EXPECT_FALSE(fs::exists(dir / "out/features.json"));
}

}  // namespace
}  // namespace salsa::harness
