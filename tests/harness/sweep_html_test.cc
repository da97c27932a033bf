#include "harness/sweep_html.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "harness/errors.h"
#include "harness/io/number_format.h"
#include "harness/run_html.h"
#include "harness/sweep_figures.h"
#include "harness/sweep_summary.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

// Every src="..." and href="..." of a page.
std::vector<std::string> References(const std::string& html) {
  std::vector<std::string> out;
  const std::regex re(R"re((?:src|href)="([^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    ++n;
  return n;
}

// Every reference is a fragment (#...) or a relative path to an existing file.
void ExpectReferencesExist(const std::string& html, const fs::path& dir) {
  const auto refs = References(html);
  EXPECT_FALSE(refs.empty());
  for (const auto& r : refs) {
    if (!r.empty() && r[0] == '#') continue;
    EXPECT_EQ(r.find(':'), std::string::npos) << "not a relative path: " << r;
    EXPECT_NE(r.rfind('/', 0), 0u) << "absolute: " << r;
    EXPECT_TRUE(fs::is_regular_file(dir / r)) << "missing: " << r;
  }
}

void ExpectSelfContained(const std::string& html) {
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

// A sweep folder made up: 2 variants x 1 scenario x 3 seeds; trial 1 failed
// (ran, no report), trial 5 did not run; the others have a report.json.
class SweepHtmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("s.yaml", "scene: x.xml\n");
    plan_ =
        MakePlan(ParseSweepSpec("scenarios: [s.yaml]\nseeds: 1-3\n"
                                "grid: {slam.min_descriptor_matches: [6, 10]}\n"
                                "gates:\n  pass_rate: {min: 0.5}\n"
                                "  ate_rmse_m: {median: {max: 0.2}}\n"
                                "  final_position_error_m: {p90: {max: 0.3}}\n"
                                "  anees_pose: {within_chi2_95: true}\n",
                                dir_ / "spec.yaml"));
    for (const auto& t : plan_.trials) {
      TrialResult r;
      r.trial = &t;
      if (t.index != 5) {
        r.ran = true;
        fs::create_directories(sweep_ / "trials" / t.id);
        dir_.Write("sweep/trials/" + t.id + "/trial.json", "{}\n");
      }
      if (t.index == 1) r.exit_code = 3, r.status = TrialStatus::kFailed;
      if (r.ran && t.index != 1) {
        r.has_report = true;
        r.exit_code = t.index == 2 ? 1 : 0;
        r.status = t.index == 2 ? TrialStatus::kMissed : TrialStatus::kPassed;
        r.passed = t.index != 2;
        r.metrics["ate_rmse_m"] = 0.05 * (t.index + 1);
        r.metrics["final_position_error_m"] = 0.03 * (t.index + 1);
        r.timing["real_time_factor"] = 2.0 + t.variant;
        r.nees_pose = {INFINITY, 2.0, 3.0, 4.0};
        dir_.Write("sweep/trials/" + t.id + "/report.json", "{}\n");
      }
      results_.push_back(r);
    }
    variants_ = SummariseSweep(plan_, results_);
  }
  testing::TempDir dir_;
  fs::path sweep_ = dir_ / "sweep";
  SweepPlan plan_;
  std::vector<TrialResult> results_;
  std::vector<VariantSummary> variants_;
};

TEST_F(SweepHtmlTest, NamesEveryGateOfEveryVariantAndLinksEachTrialThatRan) {
  const std::string html = FormatSweepIndexHtml(plan_, results_, variants_, {});
  for (const auto& g : plan_.gates) {
    EXPECT_EQ(Count(html, "<code>" + g.Name() + "</code>"), variants_.size() + 1)
        << "in the plan and per variant: " << g.Name();
  }
  for (const auto& r : results_) {
    const std::string dir = "trials/" + r.trial->id + "/";
    if (r.has_report) {
      EXPECT_EQ(Count(html, "href=\"" + dir + "report.json\""), 1u) << r.trial->index;
    } else if (r.ran) {
      EXPECT_EQ(Count(html, "href=\"" + dir + "trial.json\""), 1u)
          << "a failed trial links its trial.json";
    } else {
      EXPECT_EQ(Count(html, dir), 0u) << "a trial that did not run has no folder to link";
    }
  }
  EXPECT_NE(html.find(plan_.plan_hash), std::string::npos);
  EXPECT_NE(html.find(plan_.trials[1].id + " (s seed 2, exit 3)"), std::string::npos)
      << "the failed trial named";
  EXPECT_NE(html.find(">MISS<"), std::string::npos);
  EXPECT_NE(html.find(">missed<"), std::string::npos);
  EXPECT_NE(html.find(">not_run<"), std::string::npos);
}

TEST_F(SweepHtmlTest, ShowsPassRateIntervalAndMetricStatistics) {
  const std::string html = FormatSweepIndexHtml(plan_, results_, variants_, {});
  const auto& v = variants_[0];
  EXPECT_NE(html.find("[" + FormatNumber(v.pass_rate_ci.lo, 3) + ", " +
                      FormatNumber(v.pass_rate_ci.hi, 3) + "]"),
            std::string::npos);
  const auto& ate = v.metrics.at("ate_rmse_m");
  EXPECT_NE(html.find(FormatNumber(ate.summary.median, 4)), std::string::npos);
  EXPECT_NE(html.find("[" + FormatNumber(ate.median_ci.lo, 4) + ", " +
                      FormatNumber(ate.median_ci.hi, 4) + "]"),
            std::string::npos);
  EXPECT_EQ(Count(html, "<h2 id=\"variant-"), 2u);
}

TEST_F(SweepHtmlTest, EscapesEveryText) {
  plan_.variants[0].name = "<b>bold</b> & \"quoted\"";
  variants_[0].name = plan_.variants[0].name;
  variants_[0].gates[0].detail = "a < b";
  const std::string html = FormatSweepIndexHtml(plan_, results_, variants_, {});
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;"), std::string::npos);
  EXPECT_NE(html.find("a &lt; b"), std::string::npos);
  EXPECT_EQ(HtmlEscape("<'&\">\x01"), "&lt;&apos;&amp;&quot;&gt;?");
}

TEST_F(SweepHtmlTest, WrittenPageReferencesOnlyFilesThatExistAndNothingRemote) {
  const OutputDir out(sweep_);
  out.WriteText("summary.json", "{}\n");
  out.WriteText("trials.csv", "id\n");
  const auto figures = WriteSweepFigures(out, plan_, results_, variants_);
  ASSERT_FALSE(figures.empty());
  WriteSweepIndexHtml(out, plan_, results_, variants_, figures);
  std::ifstream in(sweep_ / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ExpectSelfContained(html);
  ExpectReferencesExist(html, sweep_);
  for (const auto& f : figures) EXPECT_EQ(Count(html, "<img src=\"" + f + "\""), 1u) << f;
  EXPECT_EQ(Count(html, "href=\"summary.json\""), 1u);
  EXPECT_EQ(Count(html, "href=\"junit.xml\""), 0u) << "not in the folder: not linked";
}

// A run folder made up: report.json and some figures.
class RunHtmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("report.json", R"({"scenario": "box<room>", "seed": 3, "passed": false,
      "failures": [{"metric": "ate_rmse_m", "value": 0.31, "bound": 0.1}],
      "metrics": {"final_position_error_m": 0.02, "ate_rmse_m": 0.31, "landmark_rmse_m": null},
      "timing": {"wall_s": 2.5, "simulated_s": 4, "real_time_factor": 1.6, "stage_ms": {"render": 10}},
      "provenance": {"version": "0.1.0", "renderer": {"egl_vendor": "Mesa"}, "seed": 3}})");
    const cv::Mat png(8, 8, CV_8UC3, cv::Scalar(10, 200, 30));
    for (const char* f : {"map.png", "errors.png", "loop_closures/closure_0001.png",
                          "detection/frame_000010/features.png",
                          "detection/frame_000002/camera.png", "extra.png"}) {
      fs::create_directories((dir_ / f).parent_path());
      cv::imwrite((dir_ / f).string(), png);
    }
    dir_.Write("detection/frame_000002/notes.txt", "not a figure");
  }
  testing::TempDir dir_;
  std::vector<Threshold> thresholds_ = {{"final_position_error_m", std::nullopt, 0.05},
                                        {"ate_rmse_m", std::nullopt, 0.1}};
};

TEST_F(RunHtmlTest, ListsTheFiguresThatExistInOrder) {
  EXPECT_EQ(RunFigurePaths(dir_.path()),
            (std::vector<std::string>{"map.png", "errors.png", "loop_closures/closure_0001.png",
                                      "detection/frame_000002/camera.png",
                                      "detection/frame_000010/features.png", "extra.png"}));
}

TEST_F(RunHtmlTest, PageHasTheThresholdsMetricsProvenanceAndFigures) {
  WriteRunIndexHtml(dir_.path(), thresholds_);
  std::ifstream in(dir_ / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ExpectSelfContained(html);
  ExpectReferencesExist(html, dir_.path());
  EXPECT_NE(html.find("box&lt;room&gt;"), std::string::npos);
  EXPECT_EQ(html.find("box<room>"), std::string::npos);
  EXPECT_NE(html.find("FAILED 1 threshold(s)"), std::string::npos);
  // Thresholds: one row each, ate failing, final position passing.
  EXPECT_NE(
      html.find("<td><code>ate_rmse_m</code></td><td class=\"num\">0.31</td><td>&lt;= 0.1</td>"
                "<td class=\"miss\">FAIL</td>"),
      std::string::npos);
  EXPECT_NE(html.find("<td><code>final_position_error_m</code></td><td "
                      "class=\"num\">0.02</td><td>&lt;= 0.05</td>"
                      "<td class=\"ok\">pass</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<code>landmark_rmse_m</code></td><td class=\"num\">null</td>"),
            std::string::npos);
  EXPECT_NE(html.find("renderer.egl_vendor"), std::string::npos);
  EXPECT_NE(html.find("stage_ms.render"), std::string::npos);
  for (const auto& f : RunFigurePaths(dir_.path()))
    EXPECT_EQ(Count(html, "<img src=\"" + f + "\""), 1u) << f;
}

TEST_F(RunHtmlTest, WithoutThresholdsListsTheFailures) {
  const std::string html = FormatRunIndexHtml(dir_.path());
  EXPECT_NE(
      html.find("<td><code>ate_rmse_m</code></td><td class=\"num\">0.31</td><td>&lt;= 0.1</td>"),
      std::string::npos);
}

TEST(RunHtml, MissingOrCorruptReportIsAnInputError) {
  testing::TempDir dir;
  EXPECT_THROW(FormatRunIndexHtml(dir.path()), InputError);
  dir.Write("report.json", "{not json");
  EXPECT_THROW(FormatRunIndexHtml(dir.path()), InputError);
}

}  // namespace
}  // namespace salsa::harness
