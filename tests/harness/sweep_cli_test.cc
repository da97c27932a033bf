// `salsa sweep` through the real binary on a small box room: plan, run (all,
// one, a shard, resumed, interrupted), merge and compare.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::RunSalsaWithPrefix;

const std::string kScenario =
    testing::BoxRoomScenario(testing::kBoxRoomPath,
                             "camera: {width_px: 160, height_px: 120}\n"
                             "thresholds:\n  odometry_final_position_error_m: {max: 1.0}\n");

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("room.xml", testing::BoxRoomScene());
    dir_.Write("s.yaml", kScenario);
    dir_.Write("spec.yaml",
               "scenarios: [s.yaml]\nseeds: 1-3\n"
               "gates:\n  pass_rate: {min: 0.9}\n  odometry_final_position_error_m: {median: {max: "
               "1.0}}\n");
  }
  testing::TempDir dir_;
};

TEST_F(SweepCli, PlanRunMergeInOneGoThenResume) {
  const auto r = RunSalsa("sweep spec.yaml --out sw -j 2", dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"plan.json", "trials.csv", "timing.csv", "summary.json", "junit.xml"}) {
    EXPECT_TRUE(fs::exists(dir_ / "sw" / f)) << f;
  }
  EXPECT_EQ(Lines(Read(dir_ / "sw" / "trials.csv")), 4);
  const auto summary = nlohmann::json::parse(Read(dir_ / "sw" / "summary.json"));
  EXPECT_EQ(summary["variants"][0]["trials"]["completed"], 3);
  EXPECT_EQ(summary["variants"][0]["metrics"]["odometry_final_position_error_m"]["n"], 3);
  EXPECT_EQ(summary["variants"][0]["pass_rate"]["rate"], 1.0);
  const std::string junit = Read(dir_ / "sw" / "junit.xml");
  EXPECT_NE(junit.find("name=\"pass_rate\""), std::string::npos) << junit;
  EXPECT_EQ(junit.find("<failure"), std::string::npos) << junit;
  // Only the report, the NEES and the log are kept by default.
  int trial_dirs = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "sw" / "trials")) {
    ++trial_dirs;
    EXPECT_TRUE(fs::exists(e.path() / "report.json"));
    EXPECT_TRUE(fs::exists(e.path() / "trial.json"));
    EXPECT_FALSE(fs::exists(e.path() / "run")) << "outputs kept without --keep all";
  }
  EXPECT_EQ(trial_dirs, 3) << "a staging folder was left behind";

  // Rerun: every trial is done, none runs again, and the summary is the same bytes.
  const std::string before = Read(dir_ / "sw" / "summary.json");
  const auto again = RunSalsa("sweep sw", dir_.path());
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("3 skipped"), std::string::npos) << again.out;
  EXPECT_EQ(Read(dir_ / "sw" / "summary.json"), before);
}

TEST_F(SweepCli, MergeWarnsWhenTrialsComeFromDifferentBuilds) {
  ASSERT_EQ(RunSalsa("sweep spec.yaml --out sw", dir_.path()).exit_code, 0);
  auto summary = nlohmann::json::parse(Read(dir_ / "sw" / "summary.json"));
  ASSERT_EQ(summary["salsa_versions"].size(), 1u);
  // One trial "from another build".
  const fs::path trial = fs::directory_iterator(dir_ / "sw" / "trials")->path() / "trial.json";
  auto tj = nlohmann::json::parse(Read(trial));
  tj["salsa_version"] = "0.0.1+other";
  std::ofstream(trial) << tj.dump(2);
  const auto r = RunSalsa("sweep merge sw 2>&1", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("2 different salsa builds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.0.1+other"), std::string::npos) << r.out;
  summary = nlohmann::json::parse(Read(dir_ / "sw" / "summary.json"));
  EXPECT_EQ(summary["salsa_versions"].size(), 2u);
}

TEST_F(SweepCli, OneTrialAtATimeGivesTheSameSummaryAsJobsInParallel) {
  ASSERT_EQ(RunSalsa("sweep plan spec.yaml --out a", dir_.path()).exit_code, 0);
  for (int i = 0; i < 3; ++i) {
    const auto r =
        RunSalsaWithPrefix("SALSA_TRIAL_INDEX=" + std::to_string(i), "sweep run a", dir_.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("1 of 3 trials selected (SALSA_TRIAL_INDEX)"), std::string::npos) << r.out;
  }
  ASSERT_EQ(RunSalsa("sweep merge a", dir_.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("sweep spec.yaml --out b -j 2", dir_.path()).exit_code, 0);
  EXPECT_EQ(Read(dir_ / "a" / "summary.json"), Read(dir_ / "b" / "summary.json"));
  EXPECT_EQ(Read(dir_ / "a" / "trials.csv"), Read(dir_ / "b" / "trials.csv"));
  // One trial at a time runs it on two threads, -j 2 each on one (timing.csv's last column).
  for (const auto& [folder, threads] : {std::pair{"a", ",2\n"}, std::pair{"b", ",1\n"}}) {
    const std::string timing = Read(dir_ / folder / "timing.csv");
    EXPECT_EQ(timing.rfind("id,index,wall_s,simulated_s,real_time_factor,threads\n", 0), 0u)
        << timing;
    int rows = 0;
    for (std::size_t p = timing.find('\n'); (p = timing.find(threads, p)) != std::string::npos; ++p)
      ++rows;
    EXPECT_EQ(rows, 3) << folder << ": " << timing;
  }

  // Compared with itself: nothing is better or worse.
  const auto c =
      RunSalsa("sweep compare a b --metric odometry_final_position_error_m", dir_.path());
  EXPECT_EQ(c.exit_code, 0) << c.out;
  EXPECT_NE(c.out.find("no detectable change"), std::string::npos) << c.out;
  EXPECT_TRUE(fs::exists(dir_ / "b" / "compare.json"));
  EXPECT_TRUE(fs::exists(dir_ / "b" / "compare.md"));

  // The speed compares too, from the trials' timing (its verdict is the wall
  // clock's: faster or slower, so only that it was compared over 3 pairs).
  const auto t = RunSalsa("sweep compare a b --metric timing.real_time_factor", dir_.path());
  EXPECT_TRUE(t.exit_code == 0 || t.exit_code == 1) << t.out;
  const std::string compared = Read(dir_ / "b" / "compare.json");
  EXPECT_NE(compared.find("\"metric\": \"timing.real_time_factor\""), std::string::npos)
      << compared;
  EXPECT_NE(compared.find("\"better\": \"higher\""), std::string::npos) << compared;
  EXPECT_NE(compared.find("\"pairs\": 3"), std::string::npos) << compared;
}

TEST_F(SweepCli, MergeBeforeEveryShardRanNamesWhatIsMissing) {
  ASSERT_EQ(RunSalsa("sweep plan spec.yaml --out sw", dir_.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("sweep run sw --shard 0/2", dir_.path()).exit_code, 0);  // trials 0 and 2
  const auto m = RunSalsa("sweep merge sw", dir_.path());
  EXPECT_EQ(m.exit_code, 1) << m.out;
  EXPECT_NE(m.out.find("1 not run"), std::string::npos) << m.out;
  EXPECT_NE(Read(dir_ / "sw" / "trials.csv").find("not_run"), std::string::npos);
  ASSERT_EQ(RunSalsa("sweep run sw --shard 1/2", dir_.path()).exit_code, 0);
  EXPECT_EQ(RunSalsa("sweep merge sw", dir_.path()).exit_code, 0);
}

TEST_F(SweepCli, AFailedTrialIsCountedAndNamedNeverDropped) {
  // The path runs into the pillar: `salsa run` refuses it (exit 2) in every trial.
  dir_.Write("wall.yaml", std::string(kScenario).replace(std::string(kScenario).find("[3.0, 3.0]"),
                                                         10, "[1.0, 3.0]"));
  dir_.Write("bad.yaml", "scenarios: [wall.yaml]\nseeds: 1\n");
  const auto r = RunSalsa("sweep bad.yaml --out sw", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("failed trial"), std::string::npos) << r.out;
  const std::string junit = Read(dir_ / "sw" / "junit.xml");
  EXPECT_NE(junit.find("1 of 1 trials failed"), std::string::npos) << junit;
  EXPECT_NE(junit.find("exit 2"), std::string::npos) << junit;
}

TEST_F(SweepCli, BadInputIsExitTwoWithNothingWritten) {
  dir_.Write("typo.yaml", "scenarios: [s.yaml]\nseeds: 1-3\ngrid: {camera.widht_px: [320]}\n");
  const auto r = RunSalsa("sweep plan typo.yaml --out sw", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("widht_px"), std::string::npos) << r.out;
  EXPECT_EQ(Lines(r.out), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "sw"));
  EXPECT_EQ(RunSalsa("sweep merge nowhere", dir_.path()).exit_code, 2);
  EXPECT_EQ(RunSalsa("sweep run nowhere", dir_.path()).exit_code, 2);
  ASSERT_EQ(RunSalsa("sweep plan spec.yaml --out sw", dir_.path()).exit_code, 0);
  EXPECT_EQ(RunSalsa("sweep run sw --index 3", dir_.path()).exit_code, 2);
  EXPECT_EQ(RunSalsa("sweep run sw -j 0", dir_.path()).exit_code, 2);
  EXPECT_EQ(RunSalsa("sweep run sw --trial-threads 3", dir_.path()).exit_code, 2);
  // Another spec into a folder that holds a plan: refused.
  dir_.Write("other.yaml", "scenarios: [s.yaml]\nseeds: 7\n");
  const auto o = RunSalsa("sweep plan other.yaml --out sw", dir_.path());
  EXPECT_EQ(o.exit_code, 2) << o.out;
  EXPECT_NE(o.out.find("another sweep"), std::string::npos) << o.out;
}

TEST_F(SweepCli, CtrlCStopsCleanlyAndKeepsFinishedTrials) {
  dir_.Write("many.yaml", "scenarios: [s.yaml]\nseeds: 1-40\n");
  const auto r = RunSalsaWithPrefix("timeout --preserve-status -s INT 4",
                                    "sweep many.yaml --out sw", dir_.path());
  EXPECT_EQ(r.exit_code, 130) << r.out;
  for (const auto& e : fs::directory_iterator(dir_ / "sw" / "trials")) {
    EXPECT_EQ(e.path().filename().string().rfind(".partial", 0), std::string::npos)
        << "staging left behind";
    EXPECT_TRUE(fs::exists(e.path() / "trial.json")) << e.path();
  }
}

TEST_F(SweepCli, APlanRunsFromAnyFolderAndRefusesAChangedScenario) {
  ASSERT_EQ(RunSalsa("sweep plan spec.yaml --out sw", dir_.path()).exit_code, 0);
  // Scenario paths in plan.json are absolute: a worker started elsewhere finds them.
  testing::TempDir elsewhere;
  const auto r = RunSalsa("sweep run '" + (dir_ / "sw").string() + "' --index 0", elsewhere.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // An edited scenario no longer matches the plan: refused before any trial runs.
  dir_.Write("s.yaml", std::string(kScenario) + "description: edited\n");
  const auto c = RunSalsa("sweep run sw --index 1", dir_.path());
  EXPECT_EQ(c.exit_code, 2) << c.out;
  EXPECT_NE(c.out.find("changed since the sweep was planned"), std::string::npos) << c.out;
}

TEST_F(SweepCli, TheAllInOneFormRunsEveryTrialWhateverEngineVariablesSay) {
  const auto r = RunSalsaWithPrefix("CI_NODE_INDEX=1 CI_NODE_TOTAL=3", "sweep spec.yaml --out sw",
                                    dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("3 of 3 trials selected (all)"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace salsa::harness
