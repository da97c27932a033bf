#include "harness/sweep_spec.h"

#include <gtest/gtest.h>

#include "harness/errors.h"
#include "harness/sweep_generated.h"
#include "harness/sweep_plan.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

const char* kScenario = R"(scene: room.xml
seed: 3
robot:
  start: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
path:
  - [3.0, 1.0]
thresholds:
  final_position_error_m: {max: 0.5}
)";

void ExpectInputError(const std::string& yaml, const std::string& needle) {
  try {
    ParseSweepSpec(yaml, "spec.yaml");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(needle), std::string::npos) << m;
    EXPECT_NE(m.find("spec.yaml"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// Found by fuzz_sweep_spec (tests/fuzz/corpus/sweep_spec/seeds_100000.yaml): the
// duplicate check was a linear search, so the largest range took minutes.
TEST(SweepSpec, TheLargestSeedRangeIsReadWhole) {
  const auto seeds = ParseSeedRange("1-100000", "s");
  ASSERT_EQ(seeds.size(), 100000u);
  EXPECT_EQ(seeds.back(), 100000u);
  EXPECT_THROW(ParseSeedRange("1-100001", "s"), InputError);
  EXPECT_THROW(ParseSeedRange("[1-100000, 5]", "s"), InputError);  // 5 twice
}

TEST(SweepSpec, SeedRangesListsAndSingleSeeds) {
  EXPECT_EQ(ParseSeedRange("1-4", "s"), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(ParseSeedRange("7", "s"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(ParseSeedRange("[1, 5-6, 9]", "s"), (std::vector<std::uint64_t>{1, 5, 6, 9}));
  EXPECT_THROW(ParseSeedRange("5-3", "s"), InputError);
  EXPECT_THROW(ParseSeedRange("[1, 1]", "s"), InputError);
  EXPECT_THROW(ParseSeedRange("-2", "s"), InputError);
  EXPECT_THROW(ParseSeedRange("a", "s"), InputError);
  EXPECT_THROW(ParseSeedRange("0-1000000000", "s"), InputError);
}

TEST(SweepSpec, ParsesEverySection) {
  const SweepSpec s = ParseSweepSpec(R"(scenarios: [a.yaml, sub/b.yaml]
seeds: 1-3
grid: {slam.min_descriptor_matches: [6, 8], camera.width_px: [320]}
set: {camera.height_px: 240}
gates:
  pass_rate: {min: 0.9}
  final_position_error_m: {median: {max: 0.05}, p90: {max: 0.1}}
  anees_pose: {within_chi2_95: true}
)",
                                     "dir/spec.yaml");
  ASSERT_EQ(s.scenarios.size(), 2u);
  EXPECT_EQ(s.scenarios[1], std::filesystem::absolute("dir/sub/b.yaml").lexically_normal());
  EXPECT_EQ(s.seeds.size(), 3u);
  ASSERT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.grid[0].dotted_key, "slam.min_descriptor_matches");
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"6", "8"}));
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].value, "240");
  ASSERT_EQ(s.gates.size(), 4u);
  EXPECT_EQ(s.gates[0].Name(), "pass_rate");
  EXPECT_EQ(*s.gates[0].min, 0.9);
  EXPECT_EQ(s.gates[1].Name(), "final_position_error_m.median");
  EXPECT_EQ(s.gates[2].Name(), "final_position_error_m.p90");
  EXPECT_EQ(s.gates[3].Name(), "anees_pose.within_chi2_95");
}

TEST(SweepSpec, BadSpecsNameTheKey) {
  ExpectInputError("seeds: 1\n", "scenarios");
  ExpectInputError("scenarios: [a.yaml]\n", "seeds");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nbogus: 2\n", "bogus");
  ExpectInputError("scenarios: []\nseeds: 1\n", "scenarios");
  ExpectInputError("scenarios: [a.yaml, a.yaml]\nseeds: 1\n", "twice");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngrid: {x: 3}\n", "grid.x");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nset: {seed: 3}\n", "set.seed");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: []\n",
                   "variants: must be a non-empty");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: [{set: {x: 1}}]\n",
                   "variants[0].name: is required");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: [{name: a b}]\n",
                   "variants[0].name: 'a b': letters, digits");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: [{name: a}, {name: a}]\n",
                   "variants[1].name: 'a' is listed twice");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: [{name: a, grid: {x: [1]}}]\n",
                   "variants[0].grid: unknown key (name, set)");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\nvariants: [{name: a, set: {seed: 2}}]\n",
                   "variants[0].set.seed");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {ate_rmse: {mean: {max: 1}}}\n",
                   "gates.ate_rmse");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {ate_rmse_m: {mode: {max: 1}}}\n",
                   "mode");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {ate_rmse_m: {mean: {below: 1}}}\n",
                   "below");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {ate_rmse_m: {mean: {max: x}}}\n", "max");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {pass_rate: {min: 1.5}}\n", "[0, 1]");
  ExpectInputError("scenarios: [a.yaml]\nseeds: 1\ngates: {anees_pose: {within_chi2_95: false}}\n",
                   "anees_pose");
  ExpectInputError("seeds: 1\ngenerated: {set: dev}\n", "generated.set");
  ExpectInputError("seeds: 1\ngenerated: {set: test, seeds: 999-1001}\n", "not in the test set");
  ExpectInputError("seeds: 1\ngenerated: {set: train, scenario: drift}\n", "generated.scenario");
  ExpectInputError("seeds: 1\ngenerated: {set: train, scenario: [loop, loop]}\n", "twice");
  ExpectInputError("seeds: 1\ngenerated: {set: train, options: {posters_max: 99}}\n",
                   "posters_max");
  ExpectInputError("seeds: 1\ngenerated: {set: train, options: {rooms: 9}}\n", "rooms");
  ExpectInputError("seeds: 1\ngenerated: {set: train, bogus: 1}\n", "generated.bogus");
  ExpectInputError("seeds: 1\ngenerated: [train]\n", "generated");
  ExpectInputError("scenarios: [a.yaml]\nseeds: [1, [2]]\n", "seeds");
  ExpectInputError(": : :\n", "spec.yaml");
}

TEST(SweepSpec, GeneratedApartmentsFromANamedSet) {
  const SweepSpec s = ParseSweepSpec(
      "seeds: 1-3\ngenerated: {set: test, seeds: 1000-1004, scenario: [loop, loop_reverse], "
      "options: {rooms: 4, "
      "posters_max: 10}}\n",
      "spec.yaml");
  ASSERT_TRUE(s.generated.has_value());
  EXPECT_TRUE(
      s.scenarios.empty());  // the apartments' scenarios are added when the sweep is planned
  EXPECT_EQ(s.generated->set, "test");
  EXPECT_EQ(s.generated->seeds, (std::vector<std::uint64_t>{1000, 1001, 1002, 1003, 1004}));
  EXPECT_EQ(s.generated->scenarios, (std::vector<std::string>{"loop", "loop_reverse"}));
  EXPECT_EQ(s.generated->rooms, 4);
  ASSERT_EQ(s.generated->options.size(), 1u);
  EXPECT_EQ(s.generated->options[0].dotted_key, "posters_max");
  // The whole set by default.
  const SweepSpec t = ParseSweepSpec("seeds: 1\ngenerated: {set: train}\n", "spec.yaml");
  EXPECT_EQ(t.generated->seeds.size(), 1000u);
  EXPECT_EQ(t.generated->scenarios, (std::vector<std::string>{"loop"}));
}

TEST(SweepSpec, LoadChecksEveryScenarioWithEveryVariant) {
  testing::TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", kScenario);
  dir.Write("ok.yaml", "scenarios: [s.yaml]\nseeds: 1-2\ngrid: {camera.width_px: [320, 160]}\n");
  EXPECT_EQ(LoadSweepSpec(dir / "ok.yaml").scenarios.size(), 1u);
  dir.Write("badgrid.yaml", "scenarios: [s.yaml]\nseeds: 1\ngrid: {camera.width_px: [320, -1]}\n");
  try {
    LoadSweepSpec(dir / "badgrid.yaml");
    ADD_FAILURE() << "a bad grid value was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.width_px=-1"), std::string::npos) << e.what();
  }
  dir.Write("badkey.yaml", "scenarios: [s.yaml]\nseeds: 1\nset: {camera.bogus: 1}\n");
  EXPECT_THROW(LoadSweepSpec(dir / "badkey.yaml"), InputError);
  dir.Write("missing.yaml", "scenarios: [nope.yaml]\nseeds: 1\n");
  EXPECT_THROW(LoadSweepSpec(dir / "missing.yaml"), InputError);
  EXPECT_THROW(LoadSweepSpec(dir / "absent.yaml"), InputError);
}

TEST(SweepSpec, EveryShippedSpecLoadsAndPlans) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(SALSA_SOURCE_DIR "/scenes/sweeps")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    SweepSpec spec = LoadSweepSpec(e.path());
    testing::TempDir sweep;  // a spec's generated apartments are made when it is planned
    AddGeneratedScenarios(&spec, sweep.path());
    const SweepPlan plan = MakePlan(spec);
    EXPECT_GT(plan.trials.size(), 0u);
    ++n;
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace salsa::harness
