#include "harness/io/report_json.h"

#include <gtest/gtest.h>

#include <limits>

namespace salsa::harness {
namespace {

Report Sample() {
  Report r;
  r.scenario = "three_rooms/loop";
  r.seed = 7;
  r.passed = false;
  r.metrics = {{"ate_rmse_m", 0.123456789},
               {"landmarks_mapped", 12},
               {"landmark_rmse_m", std::numeric_limits<double>::quiet_NaN()},
               {"final_position_error_m", 0.05}};
  r.failures = CheckThresholds(r.metrics, {{"ate_rmse_m", std::nullopt, 0.1}});
  r.timing = {.wall_s = 12.3456789,
              .simulated_s = 60,
              .real_time_factor = 4.86,
              .stage_ms = {{"render", 1.5}, {"ekf", 0.25}}};
  r.provenance = {{"version", "v0.1.0-3-gabc"},
                  {"renderer", {{"egl_platform", "device:0"}, {"gl_renderer", "NVIDIA H100"}}},
                  {"seed", 7},
                  {"seed_streams", {{"odometry.rot1", "11"}, {"laser.range", "12"}}}};
  return r;
}

TEST(ReportToJson, KeysComeInTheDesignOrder) {
  const auto j = ReportToJson(Sample());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"scenario", "seed", "passed", "failures", "alarms",
                                            "metrics", "timing", "provenance"}));
  EXPECT_EQ(j["scenario"], "three_rooms/loop");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["passed"], false);
  ASSERT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["failures"][0].dump(), R"({"metric":"ate_rmse_m","value":0.123457,"bound":0.1})");
  // The provenance as given (harness/provenance.h makes it), its key order kept.
  EXPECT_EQ(j["provenance"].dump(), Sample().provenance.dump());
  EXPECT_EQ(j["provenance"]["seed_streams"].dump(), R"({"odometry.rot1":"11","laser.range":"12"})");
  EXPECT_EQ(j["timing"]["stage_ms"].dump(), R"({"ekf":0.25,"render":1.5})");
}

TEST(TimingScalars, AreTheTimingKeysInReportOrder) {
  const auto j = ReportToJson(Sample());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j["timing"].items()) keys.push_back(k);
  std::vector<std::string> scalars;
  for (const auto& [k, v] : TimingScalars(Sample().timing)) scalars.push_back(k);
  EXPECT_EQ(scalars, (std::vector<std::string>{"wall_s", "simulated_s", "real_time_factor"}));
  EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + 3), scalars);
  EXPECT_EQ(j["timing"]["real_time_factor"].dump(), "4.86");
}

TEST(ReportToJson, RoundsNumbersWritesCountsAsIntegersAndUndefinedAsNull) {
  const auto j = ReportToJson(Sample());
  EXPECT_EQ(j["metrics"]["ate_rmse_m"].dump(), "0.123457");
  EXPECT_EQ(j["metrics"]["landmarks_mapped"].dump(), "12");
  EXPECT_TRUE(j["metrics"]["landmark_rmse_m"].is_null());
  EXPECT_EQ(j["timing"]["wall_s"].dump(), "12.3457");
}

TEST(ReportToJson, MetricsFollowTheGivenOrderThenName) {
  ReportJsonOptions o;
  o.metric_order = {"final_position_error_m", "no_such_metric", "ate_rmse_m"};
  const auto j = ReportToJson(Sample(), o);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j["metrics"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"final_position_error_m", "ate_rmse_m",
                                            "landmark_rmse_m", "landmarks_mapped"}));
}

TEST(FormatReportJson, WithoutTimingTwoRunsGiveTheSameBytes) {
  Report a = Sample(), b = Sample();
  b.timing.wall_s = 99.0;
  b.timing.real_time_factor = 0.6;
  b.timing.stage_ms["render"] = 7.0;
  b.failures.push_back(CheckThresholds({{"timing.real_time_factor", 0.6}},
                                       {{"timing.real_time_factor", 1.0, std::nullopt}})[0]);
  ReportJsonOptions no_timing;
  no_timing.include_timing = false;
  EXPECT_NE(FormatReportJson(a), FormatReportJson(b));
  const std::string text = FormatReportJson(a, no_timing);
  EXPECT_EQ(text, FormatReportJson(b, no_timing));
  EXPECT_EQ(text.find("timing"), std::string::npos);
  EXPECT_EQ(text.find("real_time_factor"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(FormatReportJson, ParsesBack) {
  const auto j = nlohmann::json::parse(FormatReportJson(Sample()));
  EXPECT_DOUBLE_EQ(j["metrics"]["final_position_error_m"].get<double>(), 0.05);
  EXPECT_EQ(j["provenance"]["renderer"]["gl_renderer"], "NVIDIA H100");
}

}  // namespace
}  // namespace salsa::harness
