// A run's Report: metrics only from the scores, timing from the wall clock, and
// thresholds checked against both (timing.real_time_factor under timing).
#include "harness/run_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/metrics/metric_names.h"
#include "harness/provenance.h"

namespace salsa::harness {
namespace {

RunData Data(double wall_s) {
  RunData d;
  d.t_s = {0.0, 0.5, 1.0, 2.0};
  d.wall_s = wall_s;
  d.threads = 1;
  d.times.detect_ms = 12.5;
  return d;
}

const sim::RendererInfo kRenderer{.egl_platform = "surfaceless_mesa",
                                  .egl_device = "",
                                  .egl_vendor = "Mesa Project",
                                  .egl_version = "1.5",
                                  .gl_vendor = "Mesa",
                                  .gl_renderer = "llvmpipe",
                                  .gl_version = "4.5"};

Scenario WithThresholds(std::vector<Threshold> thresholds) {
  Scenario sc;
  sc.name = "unit";
  sc.seed = 3;
  sc.thresholds = std::move(thresholds);
  return sc;
}

TEST(BuildReport, KeepsTheWallClockOutOfTheMetrics) {
  RunScores scores;
  scores.metrics = {{"ate_rmse_m", 0.05}};
  const Report r = BuildReport(WithThresholds({}), Data(4.0), scores, kRenderer);
  EXPECT_EQ(r.metrics, scores.metrics);
  EXPECT_DOUBLE_EQ(r.timing.simulated_s, 2.0);
  EXPECT_DOUBLE_EQ(r.timing.real_time_factor, 0.5);
  EXPECT_DOUBLE_EQ(r.timing.stage_ms.at("detect"), 12.5);
  EXPECT_EQ(r.timing.threads, 1);
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(std::isnan(
      BuildReport(WithThresholds({}), Data(0.0), scores, kRenderer).timing.real_time_factor));
}

TEST(BuildReport, ChecksATimingThresholdAgainstTheTiming) {
  RunScores scores;
  scores.metrics = {{"ate_rmse_m", 0.05}};
  const Report r = BuildReport(WithThresholds({{"ate_rmse_m", std::nullopt, 0.1},
                                               {"timing.real_time_factor", 1.0, std::nullopt}}),
                               Data(4.0), scores, kRenderer);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].metric, "timing.real_time_factor");
  EXPECT_DOUBLE_EQ(r.failures[0].value, 0.5);
  EXPECT_FALSE(r.passed);
}

// The shape every command writes (ProvenanceJson), and salsa run's report.json
// keys in the design's order.
TEST(BuildReport, FillsTheProvenanceEveryCommandWrites) {
  const Scenario sc = WithThresholds({});
  const Report r = BuildReport(sc, Data(4.0), RunScores{}, kRenderer);
  EXPECT_EQ(r.provenance, ProvenanceJson(sc, kRenderer));
  std::vector<std::string> keys;
  for (const auto& [k, v] : r.provenance.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"version", "renderer", "seed", "seed_streams"}));
  EXPECT_EQ(r.provenance["renderer"]["egl_platform"], "surfaceless_mesa");
  EXPECT_EQ(r.provenance["seed"], 3);
  const auto j = RunReportJson(r);
  keys.clear();
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"scenario", "seed", "passed", "failures", "alarms",
                                            "metrics", "timing", "provenance"}));
  EXPECT_EQ(j["provenance"], r.provenance);
}

TEST(BuildReport, WithFaultsTheProvenanceListsThemAndTheirStreams) {
  Scenario sc = WithThresholds({});
  Fault f;
  f.type = FaultType::kKidnap;
  f.from_s = f.to_s = 14;
  f.carried_s = 2;
  sc.faults = {f};
  const Report r = BuildReport(sc, Data(4.0), RunScores{}, kRenderer);
  ASSERT_TRUE(r.provenance.contains("faults"));
  EXPECT_EQ(r.provenance["faults"][0], "faults[0] (kidnap at 14 s)");
  EXPECT_EQ(r.provenance["seed_streams"]["fault.image_noise"],
            std::to_string(SeedsFor(3).fault_image_noise));
  EXPECT_TRUE(r.provenance["seed_streams"].contains("fault.laser_spurious"));
}

TEST(RunAlarms, ANeesSpikeRaisesOneNamingWhenItBegan) {
  EXPECT_TRUE(RunAlarms({{"nees_pose_spikes", 0}}).empty());
  EXPECT_TRUE(RunAlarms({}).empty());
  const auto a = RunAlarms({{"nees_pose_spikes", 577}, {"nees_pose_first_spike_s", 14}});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_NE(a[0].find("on 577 steps from 14 s on"), std::string::npos) << a[0];
  Report r;
  r.alarms = a;
  EXPECT_EQ(ReportToJson(r)["alarms"][0], a[0]);
}

TEST(ThresholdValues, AreTheMetricsAndEveryTimingMetric) {
  Report r;
  r.metrics = {{"ate_rmse_m", 0.05}};
  r.timing.wall_s = 2.0;
  r.timing.real_time_factor = 1.5;
  const auto v = ThresholdValues(r);
  EXPECT_EQ(v.size(), r.metrics.size() + TimingMetrics().size());
  for (const auto& m : TimingMetrics())
    EXPECT_TRUE(v.count(m.name)) << m.name << " has no timing value";
  EXPECT_DOUBLE_EQ(v.at("timing.real_time_factor"), 1.5);
  EXPECT_DOUBLE_EQ(v.at("ate_rmse_m"), 0.05);
}

}  // namespace
}  // namespace salsa::harness
