#include "harness/io/detect_outputs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/saliency/feature_detector.h"
#include "tests/core/saliency/synthetic_scene.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

class DetectOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("salsa_detect_outputs_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const char* const kFiles[] = {
    "fig02_candidates.png",
    "fig03_hsv_h.png",
    "fig03_hsv_s.png",
    "fig03_hsv_v.png",
    "fig05_uniformity_feature_hue.png",
    "fig06a_uniformity_feature_sat.png",
    "fig06b_uniformity_feature_val.png",
    "fig08_uniformity_background_hue.png",
    "fig09a_uniformity_background_sat.png",
    "fig09b_uniformity_background_val.png",
    "fig10_uniformity_combined.png",
    "fig12_entropy_h.png",
    "fig12_entropy_s.png",
    "fig12_entropy_v.png",
    "fig13_entropy_combined.png",
    "fig14_saliency.png",
    "fig15_selected.png",
    "fig16_panel.png",
    "features.json",
};

TEST_F(DetectOutputsTest, WritesEveryStageAndFeaturesJsonAndNoTemporaryFiles) {
  const auto scene = saliency::testing::MakeSyntheticRoom({320, 240});
  saliency::DetectionDebug debug;
  // The paper's reading: the synthetic posters' sparse keypoint blobs are too
  // thin for the defaults' core-point clustering (see feature_detector_test.cc).
  const saliency::DetectionResult result =
      saliency::FeatureDetector(saliency::DetectorOptions::Paper()).Detect(scene.bgr, &debug);
  ASSERT_GT(result.num_selected, 0);
  WriteDetectOutputs(scene.bgr, result, debug, saliency::DetectorOptions::Paper(), dir_);

  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
    ++files;
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kFiles)));
  for (const char* name : kFiles) {
    const fs::path p = dir_ / name;
    ASSERT_TRUE(fs::exists(p)) << name;
    if (p.extension() != ".png") continue;
    const cv::Mat img = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_GE(img.cols, scene.bgr.cols) << name;
  }
  EXPECT_EQ(cv::imread((dir_ / "fig16_panel.png").string()).cols, 3 * scene.bgr.cols);
  EXPECT_EQ(cv::imread((dir_ / "fig02_candidates.png").string()).cols, 2 * scene.bgr.cols);

  std::ifstream in(dir_ / "features.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["features"].size(), static_cast<size_t>(result.num_selected));
  const auto& f = j["features"][0];
  EXPECT_EQ(f["bbox"]["x"], result.features[0].bbox.x);
  EXPECT_EQ(f["num_keypoints"], result.features[0].keypoints.size());
  EXPECT_DOUBLE_EQ(f["s_in"].get<double>(), result.features[0].s_in);
  EXPECT_DOUBLE_EQ(f["ratio"].get<double>(), result.features[0].ratio);
  EXPECT_FALSE(f["contour"].empty());
  EXPECT_EQ(j["candidates"].size(), result.candidates.size());
  EXPECT_EQ(j["funnel"]["num_keypoints"], result.num_keypoints);
}

TEST_F(DetectOutputsTest, OverwritesAnEarlierRun) {
  const auto scene = saliency::testing::MakeSyntheticRoom({160, 120});
  saliency::DetectionDebug debug;
  const auto result =
      saliency::FeatureDetector(saliency::DetectorOptions::Paper()).Detect(scene.bgr, &debug);
  WriteDetectOutputs(scene.bgr, result, debug, saliency::DetectorOptions::Paper(), dir_);
  WriteDetectOutputs(scene.bgr, result, debug, saliency::DetectorOptions::Paper(), dir_);
  EXPECT_TRUE(fs::exists(dir_ / "fig16_panel.png"));
}

TEST_F(DetectOutputsTest, RefusesAnEmptyDebugAndWritesNothing) {
  const auto scene = saliency::testing::MakeSyntheticRoom({160, 120});
  const auto result = saliency::FeatureDetector(saliency::DetectorOptions{}).Detect(scene.bgr);
  EXPECT_THROW(WriteDetectOutputs(scene.bgr, result, saliency::DetectionDebug{},
                                  saliency::DetectorOptions{}, dir_),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_));
}

TEST_F(DetectOutputsTest, AnImageWithNoFeaturesStillWritesEveryFile) {
  const cv::Mat flat(60, 80, CV_8UC3, cv::Scalar(100, 110, 120));
  saliency::DetectionDebug debug;
  const auto result = saliency::FeatureDetector(saliency::DetectorOptions{}).Detect(flat, &debug);
  WriteDetectOutputs(flat, result, debug, saliency::DetectorOptions{}, dir_);
  for (const char* name : kFiles) EXPECT_TRUE(fs::exists(dir_ / name)) << name;
}

// fig03–fig15: a caption strip with text on top, the stage map unchanged under
// it (fig14: the saliency map in grey), a colour bar at the bottom.
TEST_F(DetectOutputsTest, StageImagesHaveATitleStripAboveTheUnchangedMap) {
  const auto scene = saliency::testing::MakeSyntheticRoom({320, 240});
  saliency::DetectionDebug debug;
  const saliency::DetectorOptions options = saliency::DetectorOptions::Paper();
  const saliency::DetectionResult result =
      saliency::FeatureDetector(options).Detect(scene.bgr, &debug);
  WriteDetectOutputs(scene.bgr, result, debug, options, dir_);
  for (int i = 1; i <= 16; ++i) {  // fig03_hsv_h … fig15_selected
    const cv::Mat img = cv::imread((dir_ / kFiles[i]).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << kFiles[i];
    EXPECT_GT(img.rows, scene.bgr.rows + 40) << kFiles[i];
    cv::Mat grey;
    cv::cvtColor(img(cv::Rect(0, 0, img.cols, 24)), grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey < 100), 50) << kFiles[i] << ": no title text";
  }
  // Where the saliency map lies in fig14: its rows start under the strip.
  const cv::Mat fig14 = cv::imread((dir_ / "fig14_saliency.png").string(), cv::IMREAD_GRAYSCALE);
  cv::Mat expected;
  debug.saliency.convertTo(expected, CV_8U, 255.0);
  bool found = false;
  for (int y = 0; y + expected.rows <= fig14.rows && !found; ++y)
    found = cv::norm(fig14(cv::Rect(0, y, expected.cols, expected.rows)), expected, cv::NORM_INF) ==
            0.0;
  EXPECT_TRUE(found) << "the saliency map is not in fig14 unchanged";
  EXPECT_FALSE(
      cv::norm(fig14(cv::Rect(0, 0, expected.cols, expected.rows)), expected, cv::NORM_INF) == 0.0);
}

}  // namespace
}  // namespace salsa::harness
