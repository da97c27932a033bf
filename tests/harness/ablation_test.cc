// `salsa ablate`: the ladder, its spec, its table, and the command end to end.
#include "harness/ablation.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "harness/scenario.h"
#include "harness/sweep_plan.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

const std::string kQuick = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";

TEST(AblationLadder, EveryRungIsNamedOnceAndLoadsOntoAScenario) {
  std::set<std::string> names;
  for (const auto& rung : AblationLadder()) {
    EXPECT_TRUE(names.insert(rung.name).second) << rung.name;
    EXPECT_NO_THROW(LoadScenario(kQuick, rung.set)) << rung.name;
  }
  EXPECT_EQ(AblationLadder().size(), 10u);
  EXPECT_EQ(AblationLadder().front().name, "real");
  EXPECT_TRUE(AblationLadder().front().set.empty());
  const Scenario paper = LoadScenario(kQuick, AblationLadder()[4].set);
  EXPECT_EQ(paper.detector.candidate_form, saliency::DetectorOptions::Paper().candidate_form);
}

TEST(AblationSpec, PlansEveryRungOverTheSeedsWithTheUsersSetFirst) {
  const std::string yaml =
      AblationSpecYaml(kQuick, "1-3", {{"camera.width_px", "320"}, {"camera.height_px", "240"}});
  const SweepPlan plan = MakePlan(ParseSweepSpec(yaml, "/tmp/ablation.yaml"));
  ASSERT_EQ(plan.variants.size(), AblationLadder().size());
  ASSERT_EQ(plan.trials.size(), 3 * AblationLadder().size());
  EXPECT_EQ(plan.variants[1].name, "known_association");
  const auto& o = plan.trials[3].overrides;  // known_association, seed 1
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].dotted_key + "=" + o[0].value, "camera.width_px=320");
  EXPECT_EQ(o[2].dotted_key + "=" + o[2].value, "oracle.known_association=true");
  EXPECT_EQ(o[3].dotted_key + "=" + o[3].value, "seed=1");
}

TEST(AblationTable, AMedianWithItsIntervalPerRungAndMetric) {
  VariantSummary v;
  v.name = "real";
  v.planned = 5;
  v.completed = 5;
  MetricStats s;
  s.summary.median = 0.0172;
  s.median_ci = {0.00712, 0.0291};
  v.metrics["final_position_error_m"] = s;
  const std::string md = FormatAblationMarkdown("loop", {v});
  EXPECT_NE(md.find("# Ablation of loop"), std::string::npos) << md;
  EXPECT_NE(md.find("| rung | trials | final_position_error_m | ate_rmse_m |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| real | 5 of 5 | 0.0172 [0.00712, 0.0291] | – |"), std::string::npos) << md;
}

const std::string kSmall = "--set camera.width_px=320 --set camera.height_px=240";

TEST(AblateCli, WritesTheTableTheJsonAndTheFigure) {
  testing::TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", testing::BoxRoomScenario());
  const auto r = testing::RunSalsa("ablate s.yaml --seeds 1 --out out -j 2 " + kSmall, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"ablation.yaml", "ablation.md", "ablation.json", "ablation.png",
                        "summary.json", "trials.csv", "plan.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  std::ifstream in(dir / "out" / "ablation.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["rungs"].size(), AblationLadder().size());
  EXPECT_EQ(j["rungs"][0]["name"], "real");
  EXPECT_EQ(j["rungs"][0]["completed"], 1);
  EXPECT_TRUE(j["rungs"][0]["metrics"]["final_position_error_m"]["median"].is_number());
  EXPECT_NE(r.out.find("| fine_grained | 1 of 1 |"), std::string::npos) << r.out;
  // Again into the same folder: the same plan, every trial done before.
  const auto again = testing::RunSalsa("ablate s.yaml --seeds 1 --out out " + kSmall, dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("10 skipped"), std::string::npos) << again.out;
  // Another seed range into it is another plan: refused.
  EXPECT_EQ(testing::RunSalsa("ablate s.yaml --seeds 2 --out out " + kSmall, dir.path()).exit_code,
            2);
  EXPECT_EQ(testing::RunSalsa("ablate nope.yaml --out out2", dir.path()).exit_code, 2);
  EXPECT_EQ(testing::RunSalsa("ablate s.yaml --seeds '[1' --out out3", dir.path()).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out3" / "ablation.yaml"));
}

}  // namespace
}  // namespace salsa::harness
