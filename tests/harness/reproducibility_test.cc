// Same scenario, same seed, same numbers: two runs give byte-identical outputs,
// timing excluded.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

using testing::RunSalsa;
using testing::Slurp;
using testing::TempDir;

// report.json without the part that comes from the wall clock: `timing`
// (metrics are a pure function of scenario and seed, compared whole).
std::string ReportWithoutTiming(const std::filesystem::path& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(Slurp(p));
  j.erase("timing");
  return j.dump(2);
}

// Small and short, so the test is quick: the living-room loop at 320x240.
const std::string kSmall =
    "--set camera.width_px=320 --set camera.height_px=240 --set 'path=[[2.5, 1.6], [3.6, 1.6]]'";

// The second run simulates and processes on one thread (--threads 1, as a
// sweep's trials with -j 2): the same numbers.
TEST(Reproducibility, TwoRunsWithOneSeedGiveTheSameReportOnTwoThreadsOrOne) {
  TempDir dir;
  const std::string scenario = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";
  const auto a = RunSalsa("run " + scenario + " --out a " + kSmall, dir.path());
  const auto b = RunSalsa("run " + scenario + " --out b --threads 1 " + kSmall, dir.path());
  ASSERT_LE(a.exit_code, 1) << a.out;
  ASSERT_LE(b.exit_code, 1) << b.out;
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir / "a/report.json"))["timing"]["threads"], 2);
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir / "b/report.json"))["timing"]["threads"], 1);
  EXPECT_EQ(RunSalsa("run " + scenario + " --out d --threads 3 " + kSmall, dir.path()).exit_code,
            2);
  EXPECT_EQ(ReportWithoutTiming(dir / "a/report.json"), ReportWithoutTiming(dir / "b/report.json"));
  for (const char* f : {"odometry.csv", "observations.csv", "landmarks.csv", "estimate.tum",
                        "smoothed.tum", "map_online.pgm", "map_smoothed.pgm"}) {
    EXPECT_EQ(Slurp(dir / "a" / f), Slurp(dir / "b" / f)) << f;
  }
  // Another seed gives other odometry.
  const auto c = RunSalsa("run " + scenario + " --out c --set seed=99 " + kSmall, dir.path());
  ASSERT_LE(c.exit_code, 1) << c.out;
  EXPECT_NE(Slurp(dir / "a/odometry.csv"), Slurp(dir / "c/odometry.csv"));
}

// Faults draw from their own seeded streams, on the simulation thread in tick
// order: a run with every random fault (and a moved object, which the
// processing thread sees through its own copy of the objects) repeats exactly.
TEST(Reproducibility, FaultsRepeatExactlyOnTwoThreadsOrOne) {
  TempDir dir;
  const std::string scenario = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";
  const std::string faults =
      " --set 'faults=[{type: image_noise, from_s: 0, sigma: 5}, {type: laser_spurious, "
      "from_s: 1, fraction: 0.2}, {type: object_moved, at_s: 2, body: feature_abstract, dx_m: "
      "-0.5}, {type: frozen_frames, from_s: 3, to_s: 4}, {type: light_dim, from_s: 5, factor: "
      "0.6}]'";
  const auto a = RunSalsa("run " + scenario + " --out a " + kSmall + faults, dir.path());
  const auto b =
      RunSalsa("run " + scenario + " --out b --threads 1 " + kSmall + faults, dir.path());
  ASSERT_LE(a.exit_code, 1) << a.out;
  ASSERT_LE(b.exit_code, 1) << b.out;
  EXPECT_EQ(ReportWithoutTiming(dir / "a/report.json"), ReportWithoutTiming(dir / "b/report.json"));
  for (const char* f : {"observations.csv", "map_online.pgm"}) {
    EXPECT_EQ(Slurp(dir / "a" / f), Slurp(dir / "b" / f)) << f;
  }
  const auto j = nlohmann::json::parse(Slurp(dir / "a/report.json"));
  EXPECT_GT(j["metrics"]["fault_noisy_frames"].get<double>(), 0);
  EXPECT_GT(j["metrics"]["fault_spurious_returns"].get<double>(), 0);
  EXPECT_EQ(j["metrics"]["fault_objects_moved"].get<double>(), 1);
  EXPECT_GT(j["metrics"]["fault_frames_frozen"].get<double>(), 0);
  EXPECT_EQ(j["metrics"]["repeated_frames_skipped"], j["metrics"]["fault_frames_frozen"]);
  EXPECT_EQ(j["provenance"]["faults"].size(), 5u);
  EXPECT_TRUE(j["provenance"]["seed_streams"].contains("fault.image_noise"));
}

TEST(Reproducibility, TwoRecordsWithOneSeedAreIdentical) {
  TempDir dir;
  const std::string scenario = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";
  ASSERT_EQ(RunSalsa("record " + scenario + " --out a " + kSmall, dir.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("record " + scenario + " --out b " + kSmall, dir.path()).exit_code, 0);
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "a")) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), dir / "a");
    EXPECT_EQ(Slurp(e.path()), Slurp(dir / "b" / rel)) << rel;
    ++files;
  }
  EXPECT_GT(files, 10);
  EXPECT_TRUE(std::filesystem::exists(dir / "a/index.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a/left/000000.png"));
}

}  // namespace
}  // namespace salsa::harness
