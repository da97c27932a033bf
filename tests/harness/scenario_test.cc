#include "harness/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

const char* kMinimal = R"(
scene: scene.xml
seed: 7
robot:
  start: {x_m: 1.0, y_m: 2.0, heading_deg: 90}
path:
  - [2.0, 2.0]
  - [1.0, 2.0]
)";

// The message of the InputError that parsing `yaml` raises ("" when none).
std::string ErrorOf(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    ParseScenario(yaml, "dir/s.yaml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, MinimalFileFillsDefaults) {
  const Scenario s = ParseScenario(kMinimal, "dir/s.yaml");
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.scene_path, std::filesystem::path("dir/scene.xml"));
  EXPECT_DOUBLE_EQ(s.robot.start.x_m, 1.0);
  EXPECT_NEAR(s.robot.start.theta_rad, M_PI / 2, 1e-12);
  ASSERT_EQ(s.path.size(), 2u);
  EXPECT_DOUBLE_EQ(s.path[0].x_m, 2.0);
  EXPECT_EQ(s.camera.width_px, 640);
  EXPECT_EQ(s.laser.beams, 361);
  EXPECT_TRUE(s.thresholds.empty());
}

TEST(Scenario, UnknownKeyIsAnErrorNamingIt) {
  const std::string e = ErrorOf(std::string(kMinimal) + "camera: {widht_px: 320}\n");
  EXPECT_NE(e.find("dir/s.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("camera.widht_px"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "colour: red\n").find("colour: unknown key"),
            std::string::npos);
}

TEST(Scenario, WrongTypeNamesKeyAndValue) {
  const std::string e = ErrorOf(std::string(kMinimal) + "camera: {width_px: wide}\n");
  EXPECT_NE(e.find("camera.width_px"), std::string::npos) << e;
  EXPECT_NE(e.find("'wide'"), std::string::npos) << e;
}

TEST(Scenario, MalformedYamlNamesTheLine) {
  const std::string e = ErrorOf("scene: [unclosed\nseed: 1\n");
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  EXPECT_NE(e.find("line"), std::string::npos) << e;
}

TEST(Scenario, RangesAreValidated) {
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {width_px: 0}\n").find("width_px"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {width_px: 5000}\n").find("width_px"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {fovy_deg: 179}\n").find("fovy_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {fovy_deg: 1}\n").find("fovy_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {baseline_m: -0.1}\n").find("baseline_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {rate_hz: 0}\n").find("rate_hz"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "laser: {max_range_m: 0}\n").find("max_range_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "drive: {speed_mps: -1}\n").find("speed_mps"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "camera: {rate_hz: 7}\n").find("rate_hz"),
            std::string::npos);
}

// Every section's range errors name the file, the section, the key and the value.
TEST(Scenario, RangeErrorsNameTheValue) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"stereo: {plane_min_matches: 2}\n",
       "dir/s.yaml: stereo: plane_min_matches must be in [3, 10000] (got 2)"},
      {"stereo: {sift: {sigma: 2}}\n",
       "stereo.sift: SIFT is set once, for both images, by detector.sift_*"},
      {"grid: {cell_m: -0.5}\n", "dir/s.yaml: grid: cell_m must be in [0.01, 10] (got -0.5)"},
      {"slam: {anchor_gate_chi2: 0}\n", "anchor_gate_chi2 must be -1 (off) or in (0, 1e6] (got 0"},
      {"slam: {anchored_covariance_scale: 0}\n",
       "anchored_covariance_scale must be in (0, 1000] (got 0"},
      {"slam: {track_min_descriptor_matches: 11}\n",
       "track_min_descriptor_matches must be -1 (off) or in [0, min_descriptor_matches] (got 11"},
      {"slam: {track_max_travel_m: 6}\n",
       "track_max_travel_m must be in (0, loop_min_travel_m] (got 6"},
      {"slam: {anchored_spread_covariance: maybe}\n", "anchored_spread_covariance"},
      {"detector: {sift_nfeatures: -3}\n", "-3"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string error = ErrorOf(std::string(kMinimal) + yaml);
    EXPECT_NE(error.find(expected), std::string::npos) << yaml << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;  // one line
  }
}

// Values that pass a lower bound yet used to reach an assert, an OpenCV
// exception, an allocation of gigabytes or an endless loop (the hardening
// issue's reproductions): each is refused at load naming the key and the limit.
TEST(Scenario, ValuesBeyondTheirDocumentedLimitsAreRejectedAtLoad) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"robot.start.heading_deg=1e308", "robot.start.heading_deg: must be in [-360, 360]"},
      {"drive.speed_mps=1e-300", "drive.speed_mps must be in [0.001, 10]"},
      {"drive.turn_rate_dps=1e-300", "drive.turn_rate_dps must be in [0.1, 3600]"},
      {"slam.ekf.scale_bias_var_per_m=1e3",
       "ekf.scale_bias_var_per_m must be in [0, 1] (got 1000)"},
      {"odometry.alpha2=1e308", "odometry.alpha2 must be in [0, 1]"},
      {"stereo.spread_weight=1e308", "spread_weight must be in [0, 100]"},
      {"stereo.covariance_scale=1e308", "covariance_scale must be in (0, 10000]"},
      {"slam.ekf.alpha1=1e308", "ekf.alpha1 must be in [0, 1]"},
      {"slam.ekf.alpha4=1e308", "ekf.alpha4 must be in [0, 1]"},
      {"slam.ekf.trans_var_per_m=1e308", "ekf.trans_var_per_m must be in [0, 1]"},
      {"slam.ekf.rot_var_per_m=1e308", "ekf.rot_var_per_m must be in [0, 1]"},
      {"slam.ekf.rot_var_per_rad=1e308", "ekf.rot_var_per_rad must be in [0, 1]"},
      {"slam.ekf.heading_bias_var_per_m=1e308", "ekf.heading_bias_var_per_m must be in [0, 1]"},
      {"detector.sift_sigma=1e308", "detector: sift_sigma must be in [0.1, 10]"},
      {"detector.sift_sigma=1e-308", "detector: sift_sigma must be in [0.1, 10]"},
      {"stereo.sift.sigma=2", "stereo.sift: SIFT is set once, for both images, by detector.sift_*"},
      {"grid.margin_m=1", "grid.margin_m: not a scenario key"},
      {"grid.cell_m=0.0001", "grid: cell_m must be in [0.01, 10] (got 0.0001)"},
      {"detector.ring_px=100000", "ring_px must be in [1, 500]"},
      {"detector.close_kernel_px=100000", "close_kernel_px must be in [1, 255]"},
      {"detector.sift_octave_layers=100000", "sift_octave_layers must be in [1, 10]"},
      {"detector.sigma_entropy_frac=1e-6", "sigma_entropy_frac must be in [0.001, 1]"},
      {"camera.rate_hz=1e-308", "camera.rate_hz must be in [0.01, 1000]"},
      {"laser.rate_hz=1e-308", "laser.rate_hz must be in [0.01, 1000]"},
      {"robot.radius_m=1e300", "robot.radius_m: must be in (0, 2] m"},
  };
  for (const auto& [set, expected] : cases) {
    std::string error;
    try {
      ParseScenario(kMinimal, "dir/s.yaml", {ParseOverride(set)});
    } catch (const InputError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find(expected), std::string::npos) << set << " -> " << error;
    EXPECT_EQ(error.find("dir/s.yaml"), 0u) << error;
  }
}

// yaml-cpp keeps both entries of a repeated key and `node[key]` returns the
// first: `seed: 5` then `seed: 6` ran seed 5, and a second section was never
// validated. A key that is a list (`? [a, b]`) was an internal error.
TEST(Scenario, RepeatedAndComplexKeysAreRejectedNamingThem) {
  std::string e = ErrorOf(std::string(kMinimal) + "seed: 5\nseed: 6\n");
  EXPECT_NE(e.find("seed: given twice"), std::string::npos) << e;
  e = ErrorOf(std::string(kMinimal) + "camera: {width_px: 320}\ncamera: {width_px: 0}\n");
  EXPECT_NE(e.find("camera: given twice"), std::string::npos) << e;
  e = ErrorOf(std::string(kMinimal) + "laser: {beams: 90, beams: 100}\n");
  EXPECT_NE(e.find("laser.beams: given twice"), std::string::npos) << e;
  e = ErrorOf(std::string(kMinimal) + "? [a, b]\n: 1\n");
  EXPECT_NE(e.find("a key must be a plain name"), std::string::npos) << e;
  EXPECT_EQ(e.find("dir/s.yaml"), 0u) << e;
}

// The README's rule: numbers are written plain; "320" in quotes is a string.
TEST(Scenario, QuotedNumbersAndBooleansAreRejected) {
  std::string e = ErrorOf(std::string(kMinimal) + "camera: {width_px: \"320\"}\n");
  EXPECT_NE(e.find("camera.width_px: must be an integer, got the quoted string '320'"),
            std::string::npos)
      << e;
  e = ErrorOf(kMinimal, {ParseOverride("seed='5'")});
  EXPECT_NE(e.find("seed: must be a non-negative integer"), std::string::npos) << e;
  e = ErrorOf(std::string(kMinimal) + "camera: {shadows: \"true\"}\n");
  EXPECT_NE(e.find("camera.shadows"), std::string::npos) << e;
  e = ErrorOf(std::string(kMinimal) + "stereo: {ratio_test: '0.7'}\n");
  EXPECT_NE(e.find("stereo.ratio_test"), std::string::npos) << e;
}

// Raw bytes in a value are shown escaped, never echoed onto the terminal.
TEST(Scenario, BinaryValuesAreEscapedInMessages) {
  const std::string e =
      ErrorOf(std::string(kMinimal) + "camera: {width_px: \"a\\x01\\x1b[2Jb\"}\n");
  EXPECT_NE(e.find("a\\x01\\x1b[2Jb"), std::string::npos) << e;
  EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
}

TEST(Scenario, RequiredKeysAreNamed) {
  EXPECT_NE(ErrorOf("seed: 1\n").find("scene"), std::string::npos);
  EXPECT_NE(ErrorOf("scene: a.xml\npath: [[1, 1]]\n").find("robot"), std::string::npos);
  EXPECT_NE(ErrorOf("scene: a.xml\nrobot: {start: {x_m: 1, y_m: 1}}\n").find("path"),
            std::string::npos);
  EXPECT_NE(ErrorOf("").find("empty"), std::string::npos);
}

TEST(Scenario, BadWaypointIsNamed) {
  const std::string e =
      ErrorOf("scene: a.xml\nrobot: {start: {x_m: 1, y_m: 1}}\npath:\n  - [1, 2]\n  - [3]\n");
  EXPECT_NE(e.find("path[1]"), std::string::npos) << e;
}

TEST(Scenario, ThresholdsNeedKnownMetrics) {
  const Scenario s =
      ParseScenario(std::string(kMinimal) +
                        "thresholds:\n  ate_rmse_m: {max: 0.1}\n  detection_recall: {min: 0.8}\n",
                    "s.yaml");
  ASSERT_EQ(s.thresholds.size(), 2u);
  EXPECT_EQ(s.thresholds[0].metric, "ate_rmse_m");
  EXPECT_DOUBLE_EQ(*s.thresholds[0].max, 0.1);
  EXPECT_FALSE(s.thresholds[0].min.has_value());
  const std::string e =
      ErrorOf(std::string(kMinimal) + "thresholds:\n  speed_of_light: {max: 1}\n");
  EXPECT_NE(e.find("thresholds.speed_of_light"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown metric"), std::string::npos) << e;
  EXPECT_NE(
      ErrorOf(std::string(kMinimal) + "thresholds:\n  ate_rmse_m: {maximum: 1}\n").find("maximum"),
      std::string::npos);
  // The bounds are checked by Threshold::Validate, with the key in front.
  const std::string crossed =
      ErrorOf(std::string(kMinimal) + "thresholds:\n  ate_rmse_m: {min: 2, max: 1}\n");
  EXPECT_NE(crossed.find("thresholds.ate_rmse_m"), std::string::npos) << crossed;
  EXPECT_NE(crossed.find("min is greater than max"), std::string::npos) << crossed;
  EXPECT_NE(
      ErrorOf(std::string(kMinimal) + "thresholds:\n  ate_rmse_m: {}\n").find("needs min or max"),
      std::string::npos);
}

TEST(Scenario, AThresholdMayNameTheRealTimeFactorUnderTimingOrByItsOldName) {
  const Scenario s = ParseScenario(std::string(kMinimal) +
                                       "thresholds:\n  timing.real_time_factor: {min: 1}\n"
                                       "  real_time_factor: {min: 0.5}\n",
                                   "s.yaml");
  ASSERT_EQ(s.thresholds.size(), 2u);
  EXPECT_EQ(s.thresholds[0].metric, "timing.real_time_factor");
  EXPECT_EQ(s.thresholds[1].metric, "timing.real_time_factor");  // the bare name, read as timing's
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "thresholds:\n  timing.wall_s: {max: 9}\n")
                .find("unknown metric"),
            std::string::npos);
}

TEST(Scenario, OverridesAreValidatedLikeTheFile) {
  const Scenario s =
      ParseScenario(kMinimal, "s.yaml",
                    {ParseOverride("camera.width_px=320"), ParseOverride("robot.start.x_m=1.5"),
                     ParseOverride("path=[[3, 3]]")});
  EXPECT_EQ(s.camera.width_px, 320);
  EXPECT_DOUBLE_EQ(s.robot.start.x_m, 1.5);
  ASSERT_EQ(s.path.size(), 1u);
  EXPECT_NE(ErrorOf(kMinimal, {ParseOverride("camera.width_pix=3")}).find("camera.width_pix"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal, {ParseOverride("camera.width_px=0")}).find("width_px"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal, {ParseOverride("seed.x=3")}).find("seed is not a mapping"),
            std::string::npos);
  EXPECT_THROW(ParseOverride("noequals"), InputError);
  EXPECT_THROW(ParseOverride("a..b=1"), InputError);
}

TEST(Scenario, EnumsAreSpelledOut) {
  const Scenario s = ParseScenario(
      std::string(kMinimal) + "detector: {entropy_mode: normalised_shannon}\n", "s.yaml");
  EXPECT_EQ(s.detector.entropy_mode, saliency::EntropyMode::kNormalisedShannon);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "detector: {entropy_mode: fancy}\n").find("weighted"),
            std::string::npos);
}

// detector.preset: paper starts from DetectorOptions::Paper(); the section's
// other keys change it wherever the preset stands.
TEST(Scenario, DetectorPresetPaperIsThePapersReadingAndOtherKeysChangeIt) {
  const saliency::DetectorOptions paper = saliency::DetectorOptions::Paper();
  const saliency::DetectorOptions defaults;
  ASSERT_NE(paper.cluster_link_frac, defaults.cluster_link_frac);
  ASSERT_NE(paper.min_contrast_ratio, defaults.min_contrast_ratio);
  const Scenario p = ParseScenario(std::string(kMinimal) + "detector: {preset: paper}\n", "s.yaml");
  EXPECT_EQ(p.detector.cluster_link_frac, paper.cluster_link_frac);
  EXPECT_EQ(p.detector.cluster_core_neighbours, paper.cluster_core_neighbours);
  EXPECT_EQ(p.detector.contour_levels, paper.contour_levels);
  EXPECT_EQ(p.detector.candidate_form, paper.candidate_form);
  EXPECT_EQ(p.detector.scale_large_region_entropy, paper.scale_large_region_entropy);
  EXPECT_EQ(p.detector.min_contrast_ratio, paper.min_contrast_ratio);
  const Scenario q =
      ParseScenario(std::string(kMinimal) + "detector: {ring_px: 9, preset: paper}\n", "s.yaml",
                    {ParseOverride("detector.min_contrast_ratio=1.7")});
  EXPECT_EQ(q.detector.cluster_link_frac, paper.cluster_link_frac);
  EXPECT_EQ(q.detector.ring_px, 9);
  EXPECT_EQ(q.detector.min_contrast_ratio, 1.7);
  const Scenario d =
      ParseScenario(std::string(kMinimal), "s.yaml", {ParseOverride("detector.preset=defaults")});
  EXPECT_EQ(d.detector.cluster_link_frac, defaults.cluster_link_frac);
  const std::string bad = ErrorOf(std::string(kMinimal) + "detector: {preset: papers}\n");
  EXPECT_NE(bad.find("detector.preset"), std::string::npos) << bad;
  EXPECT_NE(bad.find("defaults, paper"), std::string::npos) << bad;
}

TEST(Scenario, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(SALSA_SOURCE_DIR "/scenes")) {
    if (e.path().extension() != ".yaml") continue;
    if (e.path().parent_path().filename() == "sweeps")
      continue;  // sweep specs (sweep_spec_test.cc)
    SCOPED_TRACE(e.path().string());
    const Scenario s = LoadScenario(e.path());
    EXPECT_TRUE(std::filesystem::is_regular_file(s.scene_path)) << s.scene_path;
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(Scenario, MissingFileIsNamed) {
  try {
    LoadScenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}

TEST(Scenario, TheSaliencySourceIsAnAblationSwitchSpelledInSnakeCase) {
  const Scenario s =
      ParseScenario(kMinimal, "dir/s.yaml", {{"detector.saliency_source", "entropy"}});
  EXPECT_EQ(s.detector.saliency_source, saliency::SaliencySource::kEntropy);
  EXPECT_EQ(ParseScenario(kMinimal, "dir/s.yaml").detector.saliency_source,
            saliency::SaliencySource::kPaper);
  EXPECT_NE(ErrorOf(kMinimal, {{"detector.saliency_source", "itti"}})
                .find("detector.saliency_source: must be one of paper, uniformity, entropy, "
                      "spectral_residual, fine_grained, got 'itti'"),
            std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
