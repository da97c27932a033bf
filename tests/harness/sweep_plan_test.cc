#include "harness/sweep_plan.h"

#include <gtest/gtest.h>

#include <set>

#include "harness/errors.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

class SweepPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("a.yaml", "scene: x.xml\n");
    dir_.Write("b.yaml", "scene: y.xml\n");
  }
  SweepSpec Spec(const std::string& yaml) { return ParseSweepSpec(yaml, dir_ / "spec.yaml"); }
  testing::TempDir dir_;
};

TEST_F(SweepPlanTest, OrdersVariantsThenScenariosThenSeeds) {
  const SweepPlan p =
      MakePlan(Spec("scenarios: [a.yaml, b.yaml]\nseeds: [3, 1]\n"
                    "grid: {slam.min_descriptor_matches: [6, 8], camera.width_px: [320, 640]}\n"
                    "set: {camera.height_px: 240}\n"));
  ASSERT_EQ(p.variants.size(), 4u);
  EXPECT_EQ(p.variants[0].name, "slam.min_descriptor_matches=6,camera.width_px=320");
  EXPECT_EQ(p.variants[1].name, "slam.min_descriptor_matches=6,camera.width_px=640");
  ASSERT_EQ(p.trials.size(), 16u);
  EXPECT_EQ(p.trials[0].scenario_name, "a");
  EXPECT_EQ(p.trials[0].seed, 3u);
  EXPECT_EQ(p.trials[1].seed, 1u);
  EXPECT_EQ(p.trials[2].scenario_name, "b");
  EXPECT_EQ(p.trials[4].variant, 1);
  // set first, then the grid, then the seed: the trial's --set arguments.
  const auto& o = p.trials[5].overrides;
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].dotted_key, "camera.height_px");
  EXPECT_EQ(o[1].dotted_key + "=" + o[1].value, "slam.min_descriptor_matches=6");
  EXPECT_EQ(o[2].dotted_key + "=" + o[2].value, "camera.width_px=640");
  EXPECT_EQ(o[3].dotted_key + "=" + o[3].value, "seed=1");
  std::set<std::string> ids;
  for (const auto& t : p.trials) ids.insert(t.id);
  EXPECT_EQ(ids.size(), p.trials.size()) << "trial ids collide";
}

TEST_F(SweepPlanTest, NamedVariantsComeInOrderCrossedWithTheGrid) {
  const SweepPlan named =
      MakePlan(Spec("scenarios: [a.yaml]\nseeds: [1, 2]\n"
                    "variants:\n  - {name: real}\n"
                    "  - {name: known, set: {oracle.known_association: true}}\n"
                    "set: {camera.height_px: 240}\n"));
  ASSERT_EQ(named.variants.size(), 2u);
  EXPECT_EQ(named.variants[0].name, "real");
  EXPECT_TRUE(named.variants[0].overrides.empty());
  EXPECT_EQ(named.variants[1].name, "known");
  ASSERT_EQ(named.trials.size(), 4u);
  EXPECT_EQ(named.trials[2].variant, 1);
  const auto& o = named.trials[2].overrides;  // set, the variant's set, the seed
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].dotted_key, "camera.height_px");
  EXPECT_EQ(o[1].dotted_key + "=" + o[1].value, "oracle.known_association=true");
  EXPECT_EQ(o[2].dotted_key + "=" + o[2].value, "seed=1");
  EXPECT_NE(named.trials[0].id, named.trials[2].id);

  const SweepPlan crossed = MakePlan(
      Spec("scenarios: [a.yaml]\nseeds: 1\nvariants: [{name: a, set: {slam.loop_min_travel_m: 3}}, "
           "{name: b}]\ngrid: {camera.width_px: [320, 640]}\n"));
  ASSERT_EQ(crossed.variants.size(), 4u);
  EXPECT_EQ(crossed.variants[0].name, "a,camera.width_px=320");
  EXPECT_EQ(crossed.variants[1].name, "a,camera.width_px=640");
  EXPECT_EQ(crossed.variants[2].name, "b,camera.width_px=320");
  ASSERT_EQ(crossed.variants[1].overrides.size(), 2u);
  EXPECT_EQ(crossed.variants[1].overrides[0].dotted_key, "slam.loop_min_travel_m");
}

TEST_F(SweepPlanTest, IdsAreStableAndFollowTheContent) {
  const SweepPlan a = MakePlan(Spec("scenarios: [a.yaml]\nseeds: 1-2\n"));
  const SweepPlan b = MakePlan(Spec("scenarios: [a.yaml]\nseeds: 1-2\n"));
  EXPECT_EQ(a.plan_hash, b.plan_hash);
  EXPECT_EQ(a.trials[1].id, b.trials[1].id);
  EXPECT_EQ(a.trials[0].id.size(), 16u);
  // The same trial in a bigger plan keeps its id.
  const SweepPlan c = MakePlan(Spec("scenarios: [a.yaml]\nseeds: 1-5\n"));
  EXPECT_EQ(c.trials[1].id, a.trials[1].id);
  EXPECT_NE(c.plan_hash, a.plan_hash);
  // A changed scenario file changes its trials' ids.
  dir_.Write("a.yaml", "scene: z.xml\n");
  const SweepPlan d = MakePlan(Spec("scenarios: [a.yaml]\nseeds: 1-2\n"));
  EXPECT_NE(d.trials[0].id, a.trials[0].id);
  EXPECT_NE(d.trials[0].scenario_hash, a.trials[0].scenario_hash);
}

TEST_F(SweepPlanTest, JsonRoundTripsAndRejectsTampering) {
  const SweepPlan p =
      MakePlan(Spec("scenarios: [a.yaml, b.yaml]\nseeds: 1-3\n"
                    "grid: {camera.width_px: [320, 640]}\ngates: {pass_rate: {min: 0.5}}\n"));
  const nlohmann::json j = nlohmann::json::parse(FormatPlanJson(p));
  const SweepPlan q = PlanFromJson(j, "plan.json");
  ASSERT_EQ(q.trials.size(), p.trials.size());
  EXPECT_EQ(q.plan_hash, p.plan_hash);
  EXPECT_EQ(q.trials[7].id, p.trials[7].id);
  EXPECT_EQ(q.trials[7].overrides.back().value, p.trials[7].overrides.back().value);
  ASSERT_EQ(q.gates.size(), 1u);
  EXPECT_EQ(*q.gates[0].min, 0.5);

  nlohmann::json bad = j;
  bad["trials"][2]["seed"] = 99;
  EXPECT_THROW(PlanFromJson(bad, "plan.json"), InputError);
  bad = j;
  bad["format"] = "other";
  EXPECT_THROW(PlanFromJson(bad, "plan.json"), InputError);
  bad = j;
  bad["trials"].erase(1);
  EXPECT_THROW(PlanFromJson(bad, "plan.json"), InputError);
  EXPECT_THROW(PlanFromJson(nlohmann::json::object(), "plan.json"), InputError);
}

TEST_F(SweepPlanTest, ReadPlanOfAFolderWithoutOneIsBadInput) {
  EXPECT_THROW(ReadPlan(dir_.path()), InputError);
  dir_.Write("plan.json", "{not json");
  EXPECT_THROW(ReadPlan(dir_.path()), InputError);
  const SweepPlan p = MakePlan(Spec("scenarios: [a.yaml]\nseeds: 1\n"));
  WritePlan(dir_.path(), p);
  EXPECT_EQ(ReadPlan(dir_.path()).plan_hash, p.plan_hash);
}

}  // namespace
}  // namespace salsa::harness
