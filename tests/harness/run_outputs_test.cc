// `salsa run` on a tiny inline scene: every promised file is written, the
// report follows the DESIGN.md contract, and a missed threshold gives exit 1
// with the report still written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::TempDir;

const std::string kScenario =
    testing::BoxRoomScenario(testing::kBoxRoomPath,
                             "camera: {width_px: 320, height_px: 240}\n"
                             "thresholds:\n  odometry_final_position_error_m: {max: 100}\n");

TEST(RunOutputs, WritesEveryFileAndTheReportContract) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", kScenario);
  const auto r = RunSalsa("run s.yaml --out out", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f :
       {"report.json", "junit.xml", "truth.tum", "estimate.tum", "smoothed.tum",
        "dead_reckoning.tum", "map_online.pgm", "map_online.yaml", "map_smoothed.pgm",
        "map_dead_reckoning.pgm", "map_truth.pgm", "odometry.csv", "observations.csv",
        "landmarks.csv", "map.png", "errors.png", "loop_closures/loop_closures.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  std::ifstream in(dir / "out/report.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k :
       {"scenario", "seed", "passed", "failures", "metrics", "timing", "provenance"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["scenario"], "s");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["passed"].get<bool>());
  for (const char* m :
       {"final_position_error_m", "ate_rmse_m", "odometry_ate_rmse_m", "landmarks_mapped",
        "detection_precision", "map_occupied_precision", "nees_pose_mean"}) {
    EXPECT_TRUE(j["metrics"].contains(m)) << m;
  }
  for (const char* s : {"render", "detect", "stereo", "ekf", "grid"}) {
    EXPECT_TRUE(j["timing"]["stage_ms"].contains(s)) << s;
  }
  EXPECT_FALSE(j["provenance"]["renderer"]["gl_renderer"].get<std::string>().empty());
  std::ifstream odo(dir / "out/odometry.csv");
  std::string header;
  std::getline(odo, header);
  EXPECT_EQ(header, "t_s,drot1_rad,dtrans_m,drot2_rad");
}

TEST(RunOutputs, MissedThresholdExitsOneAndStillWritesTheReport) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  std::string s = kScenario;
  s.replace(s.find("{max: 100}"), 10, "{max: 0.0}");
  dir.Write("s.yaml", s);
  const auto r = RunSalsa("run s.yaml --out out", dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  std::ifstream in(dir / "out/report.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["passed"].get<bool>());
  ASSERT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["failures"][0]["metric"], "odometry_final_position_error_m");
  std::ifstream junit(dir / "out/junit.xml");
  const std::string xml((std::istreambuf_iterator<char>(junit)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<failure"), std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
