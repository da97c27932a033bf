#include "harness/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/sweep_merge.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

// A plan of 2 variants x 1 scenario x 4 seeds, and results made up for it.
class SweepSummaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("a.yaml", "scene: x.xml\n");
    plan_ = MakePlan(ParseSweepSpec(
        "scenarios: [a.yaml]\nseeds: 1-4\ngrid: {slam.min_descriptor_matches: [6, 8]}\n"
        "gates:\n  pass_rate: {min: 0.7}\n"
        "  ate_rmse_m: {median: {max: 0.1}, max: {max: 0.3}}\n"
        "  anees_pose: {within_chi2_95: true}\n",
        dir_ / "spec.yaml"));
    for (const auto& t : plan_.trials) {
      TrialResult r;
      r.trial = &t;
      r.ran = r.has_report = true;
      r.exit_code = 0;
      r.status = TrialStatus::kPassed;
      r.passed = true;
      r.metrics["ate_rmse_m"] = 0.01 * (t.index + 1);
      r.metrics["real_time_factor"] = 3.0 + t.index;  // timing in an older report: never summarised
      r.metrics["landmark_rmse_m"] = std::nan("");
      r.nees_pose = {INFINITY, 3.0, 3.0, 3.0};
      results_.push_back(r);
    }
  }
  testing::TempDir dir_;
  SweepPlan plan_;
  std::vector<TrialResult> results_;
};

TEST_F(SweepSummaryTest, StatisticsPerVariant) {
  const auto v = SummariseSweep(plan_, results_);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].planned, 4);
  EXPECT_EQ(v[0].completed, 4);
  EXPECT_DOUBLE_EQ(v[0].pass_rate, 1.0);
  const auto& ate = v[0].metrics.at("ate_rmse_m");
  EXPECT_EQ(ate.summary.n, 4);
  EXPECT_NEAR(ate.summary.mean, 0.025, 1e-12);
  EXPECT_NEAR(ate.summary.median, 0.025, 1e-12);
  EXPECT_LE(ate.mean_ci.lo, 0.025);
  EXPECT_GE(ate.mean_ci.hi, 0.025);
  EXPECT_NEAR(v[1].metrics.at("ate_rmse_m").summary.max, 0.08, 1e-12);
  EXPECT_EQ(v[0].metrics.at("landmark_rmse_m").nan, 4);
  EXPECT_EQ(v[0].metrics.at("landmark_rmse_m").summary.n, 0);
  EXPECT_EQ(v[0].metrics.count("real_time_factor"), 0u) << "timing must not enter the summary";
  ASSERT_EQ(v[0].anees.size(), 1u);
  EXPECT_EQ(v[0].anees[0].runs, 4);
  EXPECT_EQ(v[0].anees[0].steps, 3) << "the singular start is left out";
  EXPECT_DOUBLE_EQ(v[0].anees[0].anees_mean, 3.0);
  EXPECT_TRUE(v[0].anees[0].within());
  for (const auto& g : v[0].gates) EXPECT_TRUE(g.passed) << g.name << " " << g.detail;
}

TEST_F(SweepSummaryTest, FailedAndMissingTrialsCountAgainstThePassRateAndAreNamed) {
  results_[1].exit_code = 3;
  results_[1].status = TrialStatus::kFailed;
  results_[1].has_report = false;
  results_[2].ran = false;
  results_[3].passed = false;
  results_[3].status = TrialStatus::kMissed;
  results_[3].exit_code = 1;
  const auto v = SummariseSweep(plan_, results_);
  EXPECT_EQ(v[0].failed, 1);
  EXPECT_EQ(v[0].not_run, 1);
  EXPECT_EQ(v[0].completed, 2);
  EXPECT_DOUBLE_EQ(v[0].pass_rate, 0.25);
  ASSERT_EQ(v[0].failed_trials.size(), 1u);
  EXPECT_NE(v[0].failed_trials[0].find(plan_.trials[1].id), std::string::npos);
  EXPECT_NE(v[0].failed_trials[0].find("exit 3"), std::string::npos);
  EXPECT_FALSE(v[0].gates[0].passed);  // pass_rate 0.25 < 0.7
  const std::string junit = FormatSweepJunit(v);
  EXPECT_NE(junit.find("did not run"), std::string::npos);
  EXPECT_NE(junit.find(plan_.trials[1].id), std::string::npos);
  const std::string csv = FormatTrialsCsv(plan_, results_);
  EXPECT_NE(csv.find(",not_run"), std::string::npos);
  EXPECT_NE(csv.find(",3,failed"), std::string::npos);
}

TEST_F(SweepSummaryTest, GatesMissWhenTheStatisticIsOutOfBoundsOrUndefined) {
  for (auto& r : results_) r.metrics["ate_rmse_m"] *= 10;  // variant 0: 0.1 ... 0.4
  results_[0].metrics["ate_rmse_m"] = std::nan("");
  for (auto& r : results_) r.nees_pose = {INFINITY, 30.0, 30.0};
  const auto v = SummariseSweep(plan_, results_);
  EXPECT_EQ(v[0].gates[1].name, "ate_rmse_m.median");
  EXPECT_FALSE(v[0].gates[1].passed);  // median of 0.2, 0.3, 0.4 > 0.1
  EXPECT_NEAR(v[0].gates[1].value, 0.3, 1e-12);
  EXPECT_FALSE(v[0].gates[2].passed);  // max 0.4 > 0.3
  EXPECT_FALSE(v[0].anees[0].within());
  EXPECT_FALSE(v[0].gates[3].passed);
}

TEST_F(SweepSummaryTest, SummaryJsonIsDeterministicAndNullForNaN) {
  const auto a = SummaryJson(plan_, SummariseSweep(plan_, results_)).dump();
  const auto b = SummaryJson(plan_, SummariseSweep(plan_, results_)).dump();
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\"landmark_rmse_m\":{\"n\":0,\"nan\":4,\"mean\":null"), std::string::npos) << a;
}

}  // namespace
}  // namespace salsa::harness
