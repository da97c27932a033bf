#include "harness/figures/match_figure.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "harness/figures/figure_style.h"
#include "tests/harness/figures/figure_test_util.h"

namespace salsa::harness {
namespace {

TEST(DrawMatchPair, PutsTheImagesSideBySideAboveTheCaption) {
  const cv::Mat a(100, 200, CV_8UC3, cv::Scalar(90, 90, 90)),
      b(120, 150, CV_8UC3, cv::Scalar(60, 60, 60));
  const cv::Mat img = DrawMatchPair(a, {}, b, {}, {}, "no matches");
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, 350);
  EXPECT_GE(img.rows, 120);
  EXPECT_EQ(img.rows, 120 + kCaptionStripPx);
  EXPECT_EQ(img.at<cv::Vec3b>(50, 100), cv::Vec3b(90, 90, 90));   // the first image, untouched
  EXPECT_EQ(img.at<cv::Vec3b>(110, 300), cv::Vec3b(60, 60, 60));  // the second, right of it
}

TEST(DrawMatchPair, AMatchIsALineThroughTheSegmentMidpoint) {
  const cv::Mat a(100, 200, CV_8UC3, cv::Scalar(90, 90, 90)), b(120, 150, CV_8UC1, cv::Scalar(60));
  const std::vector<cv::KeyPoint> ka{cv::KeyPoint(30.f, 20.f, 4.f), cv::KeyPoint(50.f, 50.f, 4.f)};
  const std::vector<cv::KeyPoint> kb{cv::KeyPoint(75.f, 90.f, 4.f)};
  const cv::Mat img = DrawMatchPair(a, ka, b, kb, {{1, 0}, {5, 0}, {0, -1}},
                                    "loop closure: landmark 3, 1 descriptor match, d2 = 2.1");
  testing::MaybeDump(img, "match_figure_one");
  // From (50, 50) to (200 + 75, 90): midpoint (162.5, 70).
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(70, 162), figure::kMatchLine, 60))
      << img.at<cv::Vec3b>(70, 162);
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(70, 163), figure::kMatchLine, 60));
  // Away from the line the image is untouched.
  EXPECT_EQ(img.at<cv::Vec3b>(20, 162), cv::Vec3b(90, 90, 90));
}

TEST(DrawMatchPair, EmptyImagesAndMatchesGiveACaptionStrip) {
  const cv::Mat img = DrawMatchPair({}, {}, {}, {}, {}, "nothing");
  EXPECT_EQ(img.cols, kMinMatchFigureWidthPx);
  EXPECT_EQ(img.rows, kCaptionStripPx);
  const cv::Mat one =
      DrawMatchPair(cv::Mat(40, 60, CV_8UC3, cv::Scalar::all(0)), {}, {}, {}, {{0, 0}}, "");
  EXPECT_EQ(one.cols, 60);
}

cv::Mat RandomRows(int rows, int cols, int seed) {
  cv::Mat m(rows, cols, CV_32F);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
  return m;
}

TEST(MatchDescriptors, IdenticalRowsMatchOneToOne) {
  const cv::Mat a = RandomRows(12, 128, 7);
  const auto m = MatchDescriptors(a, a.clone());
  ASSERT_EQ(m.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(m[i], std::make_pair(i, i));
}

TEST(MatchDescriptors, TheRatioTestRejectsAnAmbiguousRow) {
  // Row 0 of a is about as far from b's rows 0 and 1 (1.0 vs 1.05): rejected.
  // Row 1 is right on b's row 2: kept.
  const cv::Mat a = (cv::Mat_<float>(2, 2) << 0, 0, 10, 10);
  const cv::Mat b = (cv::Mat_<float>(3, 2) << 1, 0, 0, 1.05f, 10, 10.1f);
  const auto m = MatchDescriptors(a, b, 0.8);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], std::make_pair(1, 2));
  // A looser ratio lets the first through too.
  EXPECT_EQ(MatchDescriptors(a, b, 0.99).size(), 2u);
  // An exact duplicate in b is always ambiguous.
  const cv::Mat dup = (cv::Mat_<float>(2, 2) << 10, 10, 10, 10);
  EXPECT_TRUE(MatchDescriptors(a.row(1), dup, 0.99).empty());
}

TEST(MatchDescriptors, EachSecondRowIsUsedOnceByTheNearest) {
  const cv::Mat a = (cv::Mat_<float>(3, 2) << 0.2f, 0, 0.1f, 0, 0.1f, 0);
  const cv::Mat b = (cv::Mat_<float>(2, 2) << 0, 0, 50, 50);
  const auto m = MatchDescriptors(a, b);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], std::make_pair(1, 0));  // rows 1 and 2 tie: the lower wins
}

TEST(MatchDescriptors, EmptyOrSingleRows) {
  EXPECT_TRUE(MatchDescriptors(cv::Mat(), RandomRows(3, 8, 1)).empty());
  EXPECT_TRUE(MatchDescriptors(RandomRows(3, 8, 1), cv::Mat()).empty());
  const cv::Mat one = RandomRows(1, 8, 2);
  EXPECT_EQ(MatchDescriptors(RandomRows(2, 8, 3), one).size(),
            1u);  // no second neighbour: kept, once
}

}  // namespace
}  // namespace salsa::harness
