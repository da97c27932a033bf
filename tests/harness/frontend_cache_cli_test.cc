// `salsa run --frontend-cache DIR`: a hit renders and detects nothing and
// gives the same report as the full run; a damaged entry is built again; a
// scenario whose faults change the images runs without the cache.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::Slurp;
using testing::TempDir;

nlohmann::ordered_json Report(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::ordered_json::parse(ss.str());
}

// What a run's numbers are: report.json less the wall clock and the cache's own note.
std::string Numbers(const fs::path& report) {
  nlohmann::ordered_json j = Report(report);
  j.erase("timing");
  j["provenance"].erase("frontend_cache");
  return j.dump(2);
}

const std::string kQuick = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";
const std::string kSmall =
    " --set camera.width_px=320 --set camera.height_px=240 --set 'path=[[2.5, 1.6], [3.6, 1.6]]'";

TEST(FrontEndCacheCli, AHitGivesTheFullRunsNumbersForOtherSeedsAndBackEndOptions) {
  TempDir dir;
  // Built by a trial at another seed and other filter options...
  const auto build = RunSalsa("run " + kQuick + " --out build --frontend-cache cache" + kSmall +
                                  " --set seed=11 --set slam.ekf.alpha1=0.05",
                              dir.path());
  ASSERT_LE(build.exit_code, 1) << build.out;
  EXPECT_NE(build.out.find("front-end cache: building"), std::string::npos) << build.out;
  EXPECT_EQ(Report(dir / "build/report.json")["provenance"]["frontend_cache"]["status"], "built");
  // ...served to this one, which matches its own full run exactly.
  const std::string sets = kSmall + " --set seed=4 --set grid.cell_m=0.2";
  const auto full = RunSalsa("run " + kQuick + " --out full" + sets, dir.path());
  const auto hit =
      RunSalsa("run " + kQuick + " --out hit --frontend-cache cache" + sets, dir.path());
  ASSERT_LE(full.exit_code, 1) << full.out;
  ASSERT_LE(hit.exit_code, 1) << hit.out;
  EXPECT_EQ(full.exit_code, hit.exit_code);
  const auto j = Report(dir / "hit/report.json");
  EXPECT_EQ(j["provenance"]["frontend_cache"]["status"], "hit");
  EXPECT_EQ(j["timing"]["stage_ms"]["detect"], 0.0);
  EXPECT_EQ(j["timing"]["stage_ms"]["stereo"], 0.0);
  EXPECT_EQ(j["provenance"]["renderer"],
            Report(dir / "full/report.json")["provenance"]["renderer"]);
  EXPECT_EQ(Numbers(dir / "hit/report.json"), Numbers(dir / "full/report.json"));
  for (const char* f : {"observations.csv", "landmarks.csv", "estimate.tum", "map_online.pgm"})
    EXPECT_EQ(Slurp(dir / "hit" / f), Slurp(dir / "full" / f)) << f;
  // The detection panels come from the entry.
  EXPECT_FALSE(fs::is_empty(dir / "hit/detection"));
}

// A sweep with -j 2: the trials sharing an entry wait for the one building
// it, so it is built once and every other trial hits it.
TEST(FrontEndCacheCli, ASweepBuildsEachEntryOnceAndTheOtherTrialsHitIt) {
  TempDir dir;
  dir.Write("spec.yaml", "scenarios: [" + kQuick +
                             "]\nseeds: 1-3\nset: {camera.width_px: 320, camera.height_px: 240}\n");
  const auto r =
      RunSalsa("sweep spec.yaml --out sweep -j 2 --frontend-cache cache 2>&1", dir.path());
  ASSERT_LE(r.exit_code, 1) << r.out;
  std::map<std::string, int> status;
  for (const auto& e : fs::directory_iterator(dir / "sweep/trials"))
    ++status[Report(e.path() / "report.json")["provenance"]["frontend_cache"]["status"]];
  EXPECT_EQ(status["built"], 1);
  EXPECT_EQ(status["hit"], 2);
}

// `--outputs report` (what a sweep's trials ask for): the report, junit.xml
// and nees_pose.csv, nothing else; an entry it builds still keeps the panels.
TEST(FrontEndCacheCli, ReportOnlyOutputsWriteTheReportAndTheEntryKeepsItsPanels) {
  TempDir dir;
  const auto r = RunSalsa(
      "run " + kQuick + " --out a --outputs report --frontend-cache cache" + kSmall, dir.path());
  ASSERT_LE(r.exit_code, 1) << r.out;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "a"))  // salsa's own dot files aside
    if (e.path().filename().string()[0] != '.') names.insert(e.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"junit.xml", "nees_pose.csv", "report.json"}));
  const auto b = RunSalsa("run " + kQuick + " --out b --frontend-cache cache" + kSmall, dir.path());
  ASSERT_LE(b.exit_code, 1) << b.out;
  EXPECT_EQ(Report(dir / "b/report.json")["provenance"]["frontend_cache"]["status"], "hit");
  EXPECT_FALSE(fs::is_empty(dir / "b/detection"));
  EXPECT_EQ(Numbers(dir / "a/report.json"), Numbers(dir / "b/report.json"));
  EXPECT_EQ(RunSalsa("run " + kQuick + " --out c --outputs some" + kSmall, dir.path()).exit_code,
            2);
}

TEST(FrontEndCacheCli, ADamagedEntryIsBuiltAgainWithAWarning) {
  TempDir dir;
  const std::string run = "run " + kQuick + " --frontend-cache cache" + kSmall;
  ASSERT_LE(RunSalsa(run + " --out a", dir.path()).exit_code, 1);
  fs::path frames;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache"))
    if (e.path().filename() == "frames.bin") frames = e.path();
  ASSERT_FALSE(frames.empty());
  std::ofstream(frames, std::ios::binary | std::ios::trunc) << "SALSAFE\n garbage";
  const auto b = RunSalsa(run + " --out b 2>&1", dir.path());
  ASSERT_LE(b.exit_code, 1) << b.out;
  EXPECT_NE(b.out.find("was damaged"), std::string::npos) << b.out;
  EXPECT_EQ(Report(dir / "b/report.json")["provenance"]["frontend_cache"]["status"], "built");
  EXPECT_EQ(Numbers(dir / "a/report.json"), Numbers(dir / "b/report.json"));
  const auto c = RunSalsa(run + " --out c", dir.path());
  EXPECT_EQ(Report(dir / "c/report.json")["provenance"]["frontend_cache"]["status"], "hit");
}

TEST(FrontEndCacheCli, ImageFaultsRunWithoutTheCacheAndBadFoldersAreRefused) {
  TempDir dir;
  const auto r = RunSalsa("run " + kQuick + " --out a --frontend-cache cache" + kSmall +
                              " --set 'faults=[{type: image_noise, from_s: 0, sigma: 4}]'",
                          dir.path());
  ASSERT_LE(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("front-end cache: off (faults[0]"), std::string::npos) << r.out;
  EXPECT_EQ(Report(dir / "a/report.json")["provenance"]["frontend_cache"]["status"], "off");
  EXPECT_EQ(
      RunSalsa("run " + kQuick + " --out b --frontend-cache ''" + kSmall, dir.path()).exit_code, 2);
  // A missing scene is reported as without the cache.
  dir.Write("s.yaml", testing::BoxRoomScenario());  // no room.xml beside it
  const auto m = RunSalsa("run s.yaml --out d --frontend-cache cache 2>&1", dir.path());
  EXPECT_EQ(m.exit_code, 2) << m.out;
  EXPECT_NE(m.out.find("no such scene file"), std::string::npos) << m.out;
  dir.Write("afile", "x");
  const auto f =
      RunSalsa("run " + kQuick + " --out c --frontend-cache afile" + kSmall + " 2>&1", dir.path());
  EXPECT_EQ(f.exit_code, 3) << f.out;
  EXPECT_NE(f.out.find("afile"), std::string::npos) << f.out;
}

}  // namespace
}  // namespace salsa::harness
