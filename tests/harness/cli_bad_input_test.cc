// Bad input through the real binary: exit code 2, a one-line message naming the
// file and the key or value, and nothing written.
#include <gtest/gtest.h>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::TempDir;

const std::string kScenario = testing::BoxRoomScenario();

class CliBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("room.xml", testing::BoxRoomScene());
    dir_.Write("ok.yaml", kScenario);
  }
  // Runs render on a scenario with `yaml`, expects exit 2 with `needle` in a
  // one-line message and no output folder.
  void ExpectBadInput(const std::string& yaml, const std::string& needle,
                      const std::string& extra = "") {
    dir_.Write("bad.yaml", yaml);
    const auto r = RunSalsa("render bad.yaml --at 1,1,0 --out out " + extra, dir_.path());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bad.yaml"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "output written for bad input";
  }
  TempDir dir_;
};

TEST_F(CliBadInput, GoodScenarioRenders) {
  const auto r = RunSalsa("render ok.yaml --at 1,1,0 --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  for (const char* f :
       {"left.png", "right.png", "depth.png", "depth_preview.png", "mask.png", "mask_ids.json",
        "scan.png", "truth_grid.pgm", "truth_grid.yaml", "render.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / f)) << f;
  }
}

TEST_F(CliBadInput, MissingScenarioFile) {
  const auto r = RunSalsa("render nope.yaml --at 1,1,0 --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("nope.yaml"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(CliBadInput, MissingSceneFile) {
  ExpectBadInput(std::string(kScenario).replace(7, 8, "gone.xml"), "gone.xml");
}

// A scenario copied to another folder keeps its relative `scene:`: the message
// prints the absolute path it tried and says how to fix it.
TEST_F(CliBadInput, CopiedScenarioNamesTheAbsoluteScenePathItTried) {
  dir_.Write("elsewhere/copy.yaml", kScenario);
  const auto r = RunSalsa("render elsewhere/copy.yaml --at 1,1,0 --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find((dir_ / "elsewhere" / "room.xml").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("relative to the scenario file"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST_F(CliBadInput, MalformedYaml) {
  ExpectBadInput("scene: [room.xml\n", "malformed YAML");
}

TEST_F(CliBadInput, UnknownKey) {
  ExpectBadInput(std::string(kScenario) + "lazer: {beams: 3}\n", "lazer");
}

TEST_F(CliBadInput, WrongType) {
  ExpectBadInput(std::string(kScenario) + "laser: {beams: many}\n", "laser.beams");
}

TEST_F(CliBadInput, NonPositiveValues) {
  ExpectBadInput(std::string(kScenario) + "drive: {speed_mps: 0}\n", "speed_mps");
  ExpectBadInput(std::string(kScenario) + "camera: {rate_hz: -5}\n", "rate_hz");
  ExpectBadInput(std::string(kScenario) + "camera: {width_px: 0}\n", "width_px");
  ExpectBadInput(std::string(kScenario) + "camera: {baseline_m: 0}\n", "baseline_m");
  ExpectBadInput(std::string(kScenario) + "laser: {max_range_m: -1}\n", "max_range_m");
}

TEST_F(CliBadInput, ResolutionAbove4096) {
  ExpectBadInput(std::string(kScenario) + "camera: {height_px: 4097}\n", "height_px");
}

TEST_F(CliBadInput, FieldOfViewOutOfRange) {
  ExpectBadInput(std::string(kScenario) + "camera: {fovy_deg: 180}\n", "fovy_deg");
  ExpectBadInput(std::string(kScenario) + "camera: {fovy_deg: 0.5}\n", "fovy_deg");
}

TEST_F(CliBadInput, MujocoCompileErrorIsPassedOn) {
  dir_.Write(
      "room.xml",
      "<mujoco><worldbody><geom type=\"box\" size=\"1\" bogus=\"2\"/></worldbody></mujoco>\n");
  ExpectBadInput(kScenario, "bogus");
}

TEST_F(CliBadInput, WaypointInsideObstacleIsNamed) {
  // (2, 2) is the pillar's centre.
  ExpectBadInput(std::string(kScenario) + "  - [2.0, 2.0]\n", "path[2]");
}

TEST_F(CliBadInput, SegmentThroughObstacleIsNamed) {
  ExpectBadInput(R"(scene: room.xml
robot:
  start: {x_m: 1.0, y_m: 2.0, heading_deg: 0}
path:
  - [3.0, 2.0]
)",
                 "path[0]");
}

TEST_F(CliBadInput, BadOverride) {
  ExpectBadInput(kScenario, "camera.width_pixels", "--set camera.width_pixels=3");
}

TEST_F(CliBadInput, BadPoseArgument) {
  const auto r = RunSalsa("render ok.yaml --at 1,x,0 --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--at"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(CliBadInput, SceneWithoutFeaturesIsAWarningNotAnError) {
  dir_.Write("room.xml", testing::BoxRoomScene(false));
  const auto r = RunSalsa("render ok.yaml --at 1,1,0 --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
}

TEST(Cli, HelpListsEveryCommandAndVersionPrints) {
  TempDir dir;
  const auto help = RunSalsa("--help", dir.path());
  EXPECT_EQ(help.exit_code, 0);
  for (const char* c : {"run", "record", "render", "detect", "detect-eval"}) {
    EXPECT_NE(help.out.find(c), std::string::npos) << c;
  }
  const auto v = RunSalsa("--version", dir.path());
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("salsa "), std::string::npos);
  const auto run_help = RunSalsa("run --help", dir.path());
  EXPECT_NE(run_help.out.find("--set"), std::string::npos);
  EXPECT_NE(run_help.out.find("ate_rmse_m"), std::string::npos);
  EXPECT_EQ(RunSalsa("frobnicate", dir.path()).exit_code, 2);
  EXPECT_EQ(RunSalsa("", dir.path()).exit_code, 2);
}

TEST(CliUsage, UsageErrorsAreOneLineWithThePrefixAndNameTheProblem) {
  TempDir dir;
  for (const std::string args : {"bogus", "run", "run --nope x.yaml", "sweep plan"}) {
    SCOPED_TRACE(args);
    const auto r = RunSalsa(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(r.out.rfind("salsa: ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_NE(RunSalsa("bogus", dir.path()).out.find("unknown command 'bogus'"), std::string::npos);
  EXPECT_NE(RunSalsa("run --nope x.yaml", dir.path()).out.find("--nope"), std::string::npos);
}

TEST(CliUsage, RunHelpExplainsEveryMetricAndShowsNoEmptyDefaults) {
  TempDir dir;
  const auto r = RunSalsa("run --help", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("=[]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ate_rmse_m"), std::string::npos);
  EXPECT_NE(r.out.find("RMS position error over the whole run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("timing.real_time_factor"), std::string::npos) << r.out;
}

// Faults are checked against the scene and the drive before anything runs.
TEST_F(CliBadInput, AFaultOnABodyTheSceneLacksNamesTheScenesFeatureBodies) {
  ExpectBadInput(testing::BoxRoomScenario(testing::kBoxRoomPath,
                                          "faults:\n  - {type: object_moved, at_s: 1, body: "
                                          "feature_sofa, dx_m: 1}\n"),
                 "faults[0] (object_moved at 1 s): body: the scene has no body 'feature_sofa' "
                 "(its feature_ bodies: feature_");
}

TEST_F(CliBadInput, AFaultAfterTheRunEndsIsRefused) {
  ExpectBadInput(
      testing::BoxRoomScenario(testing::kBoxRoomPath,
                               "faults:\n  - {type: camera_dropout, from_s: 500, to_s: 600}\n"),
      "faults[0] (camera_dropout from 500 s to 600 s): starts at 500 s, but the run "
      "ends at");
}

// detect-eval reads a generate.json beside the scene (recall by kind of image):
// one that is not salsa generate's is bad input, named before any frame renders.
TEST_F(CliBadInput, DetectEvalNamesABrokenGenerateJsonBesideTheScene) {
  dir_.Write("generate.json", "{\"objects\": [{\"name\": \"p\"}]}");
  const auto r = RunSalsa("detect-eval ok.yaml --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("generate.json: not a generate.json of salsa generate"), std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

}  // namespace
}  // namespace salsa::harness
