#include "core/saliency/level_regions.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <set>

namespace salsa::saliency {
namespace {

TEST(LabelLevelRegions, SplitsEqualLevelsIntoFourConnectedRegions) {
  // 0 0 1
  // 1 0 1
  // 1 1 0   -> {0: top-left three}, {1: right column two}, {1: bottom-left L}, {0: corner}
  const cv::Mat levels = (cv::Mat_<uchar>(3, 3) << 0, 0, 1, 1, 0, 1, 1, 1, 0);
  const LevelRegions r = LabelLevelRegions(levels);
  ASSERT_EQ(r.area_px.size(), 4u);
  const cv::Mat labels = RegionLabelImage(r, levels.size());
  EXPECT_EQ(labels.at<int>(0, 0), labels.at<int>(1, 1));
  EXPECT_NE(labels.at<int>(0, 2), labels.at<int>(1, 0));
  EXPECT_NE(labels.at<int>(2, 2), labels.at<int>(1, 1));  // diagonal only: not 4-connected
  EXPECT_EQ(r.area_px[labels.at<int>(0, 0)], 3);
  EXPECT_EQ(r.area_px[labels.at<int>(2, 0)], 3);
  const cv::Point2d c = r.centroid[labels.at<int>(2, 0)];  // (0,1), (0,2), (1,2)
  EXPECT_NEAR(c.x, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.y, 5.0 / 3.0, 1e-12);
}

TEST(LabelLevelRegions, MergesAUShapeThatMeetsOnlyAtTheBottom) {
  const cv::Mat levels = (cv::Mat_<uchar>(3, 3) << 2, 9, 2, 2, 9, 2, 2, 2, 2);
  const LevelRegions r = LabelLevelRegions(levels);
  ASSERT_EQ(r.area_px.size(), 2u);
  const cv::Mat labels = RegionLabelImage(r, levels.size());
  EXPECT_EQ(labels.at<int>(0, 0), labels.at<int>(0, 2));
  EXPECT_EQ(r.area_px[labels.at<int>(0, 0)], 7);
}

TEST(LabelLevelRegions, ExcludedPixelsBelongToNoRegion) {
  cv::Mat levels(4, 4, CV_8U, cv::Scalar(kExcludedLevel));
  levels.at<uchar>(1, 1) = 3;
  const LevelRegions r = LabelLevelRegions(levels);
  ASSERT_EQ(r.area_px.size(), 1u);
  const cv::Mat labels = RegionLabelImage(r, levels.size());
  EXPECT_EQ(labels.at<int>(0, 0), -1);
  EXPECT_EQ(labels.at<int>(1, 1), 0);
}

TEST(LabelLevelRegions, AgreesWithOpenCvComponentsPerLevelOnRandomData) {
  cv::Mat small(12, 16, CV_8U), levels;
  cv::randu(small, 0, 3);
  cv::resize(small, levels, {64, 48}, 0, 0, cv::INTER_NEAREST);
  cv::Mat noise(levels.size(), CV_8U);
  cv::randu(noise, 0, 3);
  levels.setTo(0, (noise == 0) & (levels == 1));  // ragged borders
  const LevelRegions r = LabelLevelRegions(levels);
  int expected = 0;
  std::multiset<int> expected_areas;
  for (int lv = 0; lv < 3; ++lv) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(levels == lv, labels, stats, centroids, 4);
    expected += n - 1;
    for (int k = 1; k < n; ++k) expected_areas.insert(stats.at<int>(k, cv::CC_STAT_AREA));
  }
  EXPECT_EQ(static_cast<int>(r.area_px.size()), expected);
  EXPECT_EQ(std::multiset<int>(r.area_px.begin(), r.area_px.end()), expected_areas);
}

TEST(PaintRegions, WritesEachRegionsValueAndZeroElsewhere) {
  const cv::Mat levels = (cv::Mat_<uchar>(2, 3) << 1, 1, kExcludedLevel, 4, 4, 4);
  const LevelRegions r = LabelLevelRegions(levels);
  ASSERT_EQ(r.area_px.size(), 2u);
  const cv::Mat labels = RegionLabelImage(r, levels.size());
  std::vector<float> value(2);
  value[labels.at<int>(0, 0)] = 0.25f;
  value[labels.at<int>(1, 0)] = 0.75f;
  const cv::Mat out = PaintRegions(r, value, levels.size());
  EXPECT_FLOAT_EQ(out.at<float>(0, 1), 0.25f);
  EXPECT_FLOAT_EQ(out.at<float>(0, 2), 0.0f);
  EXPECT_FLOAT_EQ(out.at<float>(1, 2), 0.75f);
}

}  // namespace
}  // namespace salsa::saliency

namespace salsa::saliency {
namespace {

TEST(LabelLevelRegions, QuantisingOnTheFlyEqualsLabellingTheLevelsImage) {
  cv::Mat hue(40, 50, CV_16U), valid(40, 50, CV_8U);
  cv::randu(hue, 0, 360);
  cv::randu(valid, 0, 4);
  valid = valid > 0;
  std::vector<uchar> table(360);
  for (int g = 0; g < 360; ++g) table[g] = static_cast<uchar>(g * 4 / 360);
  cv::Mat levels(hue.size(), CV_8U);
  for (int r = 0; r < hue.rows; ++r)
    for (int c = 0; c < hue.cols; ++c)
      levels.at<uchar>(r, c) =
          valid.at<uchar>(r, c) ? table[hue.at<uint16_t>(r, c)] : kExcludedLevel;
  const LevelRegions a = LabelLevelRegions(levels);
  const LevelRegions b = LabelLevelRegions(hue, table, valid);
  EXPECT_EQ(a.area_px, b.area_px);
  EXPECT_EQ(cv::countNonZero(RegionLabelImage(a, hue.size()) != RegionLabelImage(b, hue.size())),
            0);
}

}  // namespace
}  // namespace salsa::saliency
