// `salsa replay DATASET`: a recording replayed gives `salsa run`'s numbers for
// the same scenario and seed (and for the same back-end overrides); a --set the
// recording fixes is refused; a missing, truncated or corrupted dataset ends in
// exit 2 naming the file, with nothing written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <functional>
#include <sstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::Slurp;
using testing::Spit;
using testing::TempDir;

// What a run's numbers are: report.json less the wall clock and provenance.
std::string Numbers(const fs::path& report) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(Slurp(report));
  j.erase("timing");
  j.erase("provenance");
  return j.dump(2);
}

const std::string kQuick = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";
const std::string kSmall =
    " --set camera.width_px=320 --set camera.height_px=240 --set 'path=[[2.5, 1.6], [3.6, 1.6]]'";

// One recording shared by the tests of this file (recorded once, ~2 s).
const fs::path& Recording() {
  static TempDir dir;
  static const bool recorded = [] {
    const auto r = RunSalsa("record " + kQuick + " --out rec" + kSmall, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return r.exit_code == 0;
  }();
  static const fs::path rec = dir / "rec";
  EXPECT_TRUE(recorded);
  return rec;
}

TEST(ReplayCli, AReplayOfARecordingGivesTheRunsNumbers) {
  TempDir dir;
  const auto run = RunSalsa("run " + kQuick + " --out run" + kSmall, dir.path());
  const auto replay = RunSalsa("replay " + Recording().string() + " --out replay", dir.path());
  ASSERT_LE(run.exit_code, 1) << run.out;
  ASSERT_EQ(replay.exit_code, run.exit_code) << replay.out;
  EXPECT_EQ(Numbers(dir / "replay/report.json"), Numbers(dir / "run/report.json"));
  for (const char* f : {"observations.csv", "landmarks.csv", "odometry.csv", "estimate.tum",
                        "truth.tum", "map_online.pgm", "map_truth.pgm", "junit.xml"})
    EXPECT_EQ(Slurp(dir / "replay" / f), Slurp(dir / "run" / f)) << f;
  const auto j = nlohmann::ordered_json::parse(Slurp(dir / "replay/report.json"));
  const auto rec = nlohmann::ordered_json::parse(Slurp(Recording() / "index.json"));
  EXPECT_EQ(j["provenance"]["replay"]["format"], "salsa-record-2");
  EXPECT_EQ(j["provenance"]["renderer"], rec["provenance"]["renderer"]);
  EXPECT_EQ(j["scenario"], "quick");
  EXPECT_FALSE(fs::is_empty(dir / "replay/detection"));
}

TEST(ReplayCli, BackEndOverridesGiveTheRunsNumbersWithTheSameOverrides) {
  TempDir dir;
  const std::string sets =
      " --set slam.ekf.alpha1=0.05 --set slam.association_gate_chi2=9 --set grid.log_odds_hit=1.2";
  const auto run = RunSalsa("run " + kQuick + " --out run" + kSmall + sets, dir.path());
  const auto replay = RunSalsa(
      "replay " + Recording().string() + " --out replay --threads 1 --outputs report" + sets,
      dir.path());
  ASSERT_LE(run.exit_code, 1) << run.out;
  ASSERT_EQ(replay.exit_code, run.exit_code) << replay.out;
  EXPECT_EQ(Numbers(dir / "replay/report.json"), Numbers(dir / "run/report.json"));
  EXPECT_FALSE(fs::exists(dir / "replay/observations.csv"));  // --outputs report
}

TEST(ReplayCli, ASetTheRecordingFixesIsRefused) {
  TempDir dir;
  for (const char* set : {"camera.width_px=160", "seed=9", "laser.range_noise_m=0.1",
                          "grid.cell_m=0.2", "odometry.alpha1=0.1", "path=[[1, 1]]"}) {
    const auto r = RunSalsa(
        "replay " + Recording().string() + " --out replay --set '" + set + "' 2>&1", dir.path());
    EXPECT_EQ(r.exit_code, 2) << set << ": " << r.out;
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_NE(r.out.find("--set " + key + ": the recording fixes it"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "replay")) << set;
  }
}

// A copy of the recording with one damage done to it.
struct Damage {
  const char* name;
  std::function<void(const fs::path&)> apply;
  const char* file_named;  // the file the message must name
};

TEST(ReplayCli, AMissingTruncatedOrCorruptedDatasetIsExit2NamingTheFile) {
  const auto replace = [](const char* file, const char* from, const char* to) {
    return [=](const fs::path& d) {
      std::string s = Slurp(d / file);
      const auto at = s.find(from);
      ASSERT_NE(at, std::string::npos) << file << ": " << from;
      s.replace(at, std::string(from).size(), to);
      Spit(d / file, s);
    };
  };
  const auto truncate = [](const char* file, double keep) {
    return [=](const fs::path& d) {
      const std::string s = Slurp(d / file);
      Spit(d / file, s.substr(0, static_cast<std::size_t>(s.size() * keep)));
    };
  };
  const std::vector<Damage> damages = {
      {"no index", [](const fs::path& d) { fs::remove(d / "index.json"); }, "index.json"},
      {"index not JSON", truncate("index.json", 0.5), "index.json"},
      {"older format", replace("index.json", "salsa-record-2", "salsa-record-1"), "index.json"},
      {"tick count", replace("index.json", "\"ticks\": ", "\"ticks\": 1"), "ticks.csv"},
      {"ticks truncated", truncate("ticks.csv", 0.6), "ticks.csv"},
      {"ticks header", replace("ticks.csv", "tick,t_s", "tick,time"), "ticks.csv"},
      {"scan not a number", replace("scans.csv", "\n0,", "\n0,x"), "scans.csv"},
      {"scans truncated", truncate("scans.csv", 0.5), "scans.csv"},
      {"no scans", [](const fs::path& d) { fs::remove(d / "scans.csv"); }, "scans.csv"},
      {"frame at the wrong tick", replace("frames.csv", "\n0,0,", "\n0,1,"), "frames.csv"},
      {"visible object out of range", replace("visible.csv", "\n0,", "\n0,999"), "visible.csv"},
      {"no left image", [](const fs::path& d) { fs::remove(d / "left/000001.png"); },
       "left/000001.png"},
      {"left image not a PNG", [](const fs::path& d) { Spit(d / "left/000002.png", "not a png"); },
       "left/000002.png"},
      {"right image of another size",
       [](const fs::path& d) {
         fs::copy_file(d / "object_ids/000000.png", d / "right/000000.png",
                       fs::copy_options::overwrite_existing);
       },
       "right/000000.png"},
      {"object id beyond objects.csv",
       [](const fs::path& d) {
         cv::Mat ids = cv::imread((d / "object_ids/000000.png").string(), cv::IMREAD_UNCHANGED);
         ids.at<std::uint16_t>(0, 0) = 16 + 999;
         cv::imwrite((d / "object_ids/000000.png").string(), ids);
       },
       "object_ids/000000.png"},
      {"truth grid truncated", truncate("truth_grid.pgm", 0.9), "truth_grid.pgm"},
      {"scenario broken", [](const fs::path& d) { Spit(d / "scenario.yaml", "seed: [\n"); },
       "scenario.yaml"},
  };
  for (const auto& damage : damages) {
    TempDir dir;
    fs::copy(Recording(), dir / "rec", fs::copy_options::recursive);
    damage.apply(dir / "rec");
    const auto r = RunSalsa("replay rec --out replay 2>&1", dir.path());
    EXPECT_EQ(r.exit_code, 2) << damage.name << ": " << r.out;
    EXPECT_NE(r.out.find(damage.file_named), std::string::npos) << damage.name << ": " << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << damage.name << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir / "replay/report.json")) << damage.name;
  }
}

TEST(ReplayCli, AFolderThatIsNoDatasetIsExit2) {
  TempDir dir;
  fs::create_directories(dir / "empty");
  auto r = RunSalsa("replay empty 2>&1", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("index.json"), std::string::npos) << r.out;
  r = RunSalsa("replay nowhere 2>&1", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no such dataset folder"), std::string::npos) << r.out;
  r = RunSalsa("replay " + Recording().string() + " --out " + Recording().string() + " 2>&1",
               dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("is the dataset itself"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace salsa::harness
