// Values that pass the parser but used to reach an assert (exit 134), an
// allocation of gigabytes (exit 4), an endless loop or a silently wrong run:
// through the real binary each now ends in exit 2 with a one-line message
// naming the key, the value or the limit, and nothing written.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::TempDir;

const std::string kScenario =
    testing::BoxRoomScenario("  - [3.0, 1.0]\n", "camera: {width_px: 160, height_px: 120}\n");

// Two 60 m walls: a 1 cm grid over them has 36 million cells.
const char* kHugeScene = R"(<mujoco model="huge">
  <worldbody>
    <light pos="2 2 2.4" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="40 40 0.1"/>
    <geom name="wall_x" type="box" size="30 0.05 1.25" pos="30 -0.05 1.25"/>
    <geom name="wall_y" type="box" size="0.05 30 1.25" pos="-0.05 30 1.25"/>
    <body name="feature_poster" pos="1 0.02 1.2"><geom type="box" size="0.3 0.01 0.2"/></body>
  </worldbody>
</mujoco>
)";

const char* kFloorOnlyScene = R"(<mujoco model="floor_only">
  <worldbody>
    <light pos="2 2 2.4" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="feature_poster" pos="1 1 1.5"><geom type="box" size="0.3 0.01 0.2"/></body>
  </worldbody>
</mujoco>
)";

class CliHostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("room.xml", testing::BoxRoomScene());
    dir_.Write("ok.yaml", kScenario);
  }
  void ExpectBadInput(const std::string& command, const std::string& needle) {
    const auto r = RunSalsa(command + " --out out", dir_.path());
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << command << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out"))
        << command << ": output written for bad input";
  }
  TempDir dir_;
};

TEST_F(CliHostileInput, NoGeometryAtLaserHeightIsNamedNotAnAssert) {
  for (const char* cmd : {"run", "record", "detect-eval", "render"}) {
    const std::string extra = std::string(cmd) == "render" ? " --at 1,1,0" : "";
    ExpectBadInput(std::string(cmd) + " ok.yaml --set laser.height_m=3" + extra,
                   "laser.height_m = 3: no geometry of the scene");
  }
  dir_.Write("floor.xml", kFloorOnlyScene);
  dir_.Write("floor.yaml", std::string(kScenario).replace(7, 8, "floor.xml"));
  ExpectBadInput("run floor.yaml", "no geometry of the scene");
}

// A scored run needs something to detect, a floor to stand on, and its
// features inside the house; `render` (for looking at scenes) only warns.
TEST_F(CliHostileInput, ScenesARunCannotScoreAreRefusedNamingWhatIsMissing) {
  std::string room = testing::BoxRoomScene(false);
  dir_.Write("room.xml", room);
  ExpectBadInput("run ok.yaml", "the scene has no feature_ body");
  ExpectBadInput("detect-eval ok.yaml", "the scene has no feature_ body");
  const std::string floor_line = room.substr(room.find("    <geom name=\"floor\""));
  std::string no_floor = testing::BoxRoomScene(true);
  no_floor.erase(no_floor.find("    <geom name=\"floor\""), floor_line.find('\n') + 1);
  dir_.Write("room.xml", no_floor);
  ExpectBadInput("run ok.yaml", "the scene has no floor");
  std::string outside = testing::BoxRoomScene(true);
  outside.replace(outside.find("pos=\"3.98 1 1.2\""), 16, "pos=\"9.00 1 1.2\"");
  dir_.Write("room.xml", outside);
  ExpectBadInput("record ok.yaml",
                 "body 'feature_poster' at (9.00, 1.00) lies outside the scene, whose walls span");
}

TEST_F(CliHostileInput, StartAndPathOutsideTheSceneAreRejected) {
  ExpectBadInput("run ok.yaml --set robot.start.x_m=50 --set robot.start.y_m=50",
                 "robot.start (50.000, 50.000) is outside the scene");
  ExpectBadInput("run ok.yaml --set 'path=[[3, 1], [1e300, 1e300]]'", "path[1]");
  ExpectBadInput("run ok.yaml --set robot.start.x_m=1e300 --set robot.start.y_m=1e300",
                 "is outside the scene");
}

TEST_F(CliHostileInput, RenderAtAPoseInAWallOrOutsideTheHouseIsRejected) {
  ExpectBadInput("render ok.yaml --at 2,2,0",
                 "--at (2.000, 2.000) is inside or within robot.radius_m");
  ExpectBadInput("render ok.yaml --at 50,50,0", "--at (50.000, 50.000) is outside the scene");
  ExpectBadInput("render ok.yaml --at 1,1,1e308", "heading_deg must be in [-360, 360]");
}

TEST_F(CliHostileInput, AGridTooLargeForTheSceneIsRefusedBeforeAllocatingIt) {
  dir_.Write("huge.xml", kHugeScene);
  dir_.Write("huge.yaml", std::string(kScenario).replace(7, 8, "huge.xml"));
  ExpectBadInput("run huge.yaml --set grid.cell_m=0.01", "more than the limit of 25000000");
}

TEST_F(CliHostileInput, ADriveTooLongForItsTickRateIsRefusedNotEndless) {
  ExpectBadInput(
      "run ok.yaml --set drive.speed_mps=0.001 --set drive.tick_hz=10000 --set camera.rate_hz=10 "
      "--set laser.rate_hz=10",
      "takes more than 3000000 ticks");
}

TEST_F(CliHostileInput, VanishingRatesAndHugeNoiseAreRejectedAtLoad) {
  ExpectBadInput("run ok.yaml --set camera.rate_hz=1e-308",
                 "camera.rate_hz must be in [0.01, 1000]");
  ExpectBadInput("run ok.yaml --set robot.start.heading_deg=1e308", "robot.start.heading_deg");
  ExpectBadInput("run ok.yaml --set drive.speed_mps=1e-300", "drive.speed_mps");
  ExpectBadInput("run ok.yaml --set slam.ekf.scale_bias_var_per_m=1e3",
                 "slam: ekf.scale_bias_var_per_m");
  ExpectBadInput("detect-eval ok.yaml --set detector.ring_px=100000",
                 "ring_px must be in [1, 500]");
}

TEST_F(CliHostileInput, RepeatedAndComplexKeysAreBadInputNotInternalErrors) {
  dir_.Write("dup.yaml", std::string(kScenario) + "seed: 6\n");
  ExpectBadInput("run dup.yaml", "seed: given twice");
  dir_.Write("complex.yaml", std::string(kScenario) + "? [a, b]\n: 1\n");
  ExpectBadInput("run complex.yaml", "a key must be a plain name");
  dir_.Write("quoted.yaml", std::string(kScenario) + "laser: {beams: \"90\"}\n");
  ExpectBadInput("run quoted.yaml", "laser.beams: must be an integer, got the quoted string '90'");
}

TEST_F(CliHostileInput, AnInvalidEglDeviceIdIsAnEnvironmentErrorNotASilentFallback) {
  for (const char* bad : {"99", "abc"}) {
    const auto r = testing::RunSalsaWithPrefix(std::string("env MUJOCO_EGL_DEVICE_ID=") + bad,
                                               "render ok.yaml --at 1,1,0 --out out", dir_.path());
    EXPECT_EQ(r.exit_code, 3) << r.out;
    EXPECT_NE(r.out.find(std::string("MUJOCO_EGL_DEVICE_ID=") + bad), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace salsa::harness
