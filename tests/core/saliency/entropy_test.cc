#include "core/saliency/entropy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace salsa::saliency {
namespace {

// Eq. 4 over all pairs, for comparison with the grid.
std::vector<double> BruteForce(const std::vector<cv::Point2d>& c, double sigma, EntropyMode mode) {
  std::vector<double> e(c.size(), 0.0);
  for (size_t i = 0; i < c.size(); ++i) {
    double sp = 0.0, splp = 0.0;
    for (size_t j = 0; j < c.size(); ++j) {
      if (i == j) continue;
      const double d = std::hypot(c[i].x - c[j].x, c[i].y - c[j].y);
      if (d > 3.0 * sigma) continue;
      const double p = std::exp(-d * d / (2.0 * sigma * sigma));
      sp += p;
      splp += -p * std::log(p);
    }
    if (mode == EntropyMode::kWeighted) {
      e[i] = splp;
    } else {
      // q over the neighbours and the centre itself (p = 1).
      const double z = 1.0 + sp;
      double h = -(1.0 / z) * std::log(1.0 / z);
      for (size_t j = 0; j < c.size(); ++j) {
        if (i == j) continue;
        const double d = std::hypot(c[i].x - c[j].x, c[i].y - c[j].y);
        if (d > 3.0 * sigma) continue;
        const double q = std::exp(-d * d / (2.0 * sigma * sigma)) / z;
        h += -q * std::log(q);
      }
      e[i] = h;
    }
  }
  return e;
}

TEST(CentreEntropies, GridEqualsAllPairsOnRandomCentres) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
  std::vector<cv::Point2d> centres(400);
  for (auto& p : centres) p = {x(rng), y(rng)};
  for (EntropyMode mode : {EntropyMode::kWeighted, EntropyMode::kNormalisedShannon}) {
    const auto grid = CentreEntropies(centres, 19.2, mode);
    const auto brute = BruteForce(centres, 19.2, mode);
    for (size_t i = 0; i < centres.size(); ++i) EXPECT_NEAR(grid[i], brute[i], 1e-9) << i;
  }
}

TEST(CentreEntropies, TwoCentresOneSigmaApart) {
  const std::vector<cv::Point2d> c = {{0, 0}, {10, 0}};
  const auto e = CentreEntropies(c, 10.0, EntropyMode::kWeighted);
  const double p = std::exp(-0.5);
  EXPECT_NEAR(e[0], -p * std::log(p), 1e-12);
  EXPECT_NEAR(e[1], e[0], 1e-12);
  const auto far = CentreEntropies({{0, 0}, {31, 0}}, 10.0, EntropyMode::kWeighted);
  EXPECT_EQ(far[0], 0.0);  // beyond 3σ: no neighbour
}

TEST(CentreEntropies, MoreCloseCentresGiveHigherEntropy) {
  std::vector<cv::Point2d> sparse = {{100, 100}, {140, 100}};
  std::vector<cv::Point2d> dense;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) dense.push_back({100.0 + 8 * i, 100.0 + 8 * j});
  for (EntropyMode mode : {EntropyMode::kWeighted, EntropyMode::kNormalisedShannon}) {
    EXPECT_GT(CentreEntropies(dense, 19.2, mode)[12], CentreEntropies(sparse, 19.2, mode)[0]);
  }
}

TEST(ComputeEntropy, ManyColouredRegionIsHigherThanAFlatOne) {
  // Left half: a grid of small patches in many colours; right half: one flat colour.
  cv::Mat bgr(120, 240, CV_8UC3, cv::Scalar(90, 140, 200));
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int r = 0; r < 120; r += 8)
    for (int c = 0; c < 120; c += 8) {
      // One draw per statement (argument order is unspecified; gcc's, right to left).
      const int red = byte(rng), green = byte(rng), blue = byte(rng);
      bgr(cv::Rect(c, r, 8, 8)).setTo(cv::Scalar(blue, green, red));
    }
  DetectorOptions o;
  const EntropyMaps e = ComputeEntropy(ToHsv(bgr, o.min_saturation_for_hue), o, true);
  const double textured = cv::mean(e.combined(cv::Rect(0, 0, 120, 120)))[0];
  const double flat = cv::mean(e.combined(cv::Rect(130, 0, 110, 120)))[0];
  EXPECT_GT(textured, 0.3);
  EXPECT_GT(textured, 5.0 * flat);
  double lo, hi;
  cv::minMaxLoc(e.combined, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_FLOAT_EQ(static_cast<float>(hi), 1.0f);
  for (int c = 0; c < 3; ++c) {
    cv::minMaxLoc(e.channel[c], &lo, &hi);
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0 + 1e-6);
  }
}

TEST(ComputeEntropy, UniformImageHasZeroEntropyEverywhere) {
  const cv::Mat bgr(50, 70, CV_8UC3, cv::Scalar(30, 60, 90));
  const EntropyMaps e = ComputeEntropy(ToHsv(bgr, 30), DetectorOptions{});
  EXPECT_EQ(cv::countNonZero(e.combined), 0);
}

// A big flat region whose centroid sits among many small regions takes their
// entropy in the paper's painting; scaled, it gets E_i × π(3σ)² / area, and the
// small regions (each below the disc) keep theirs.
TEST(EntropyMap, LargeRegionsAreScaledByTheNeighbourhoodDiscOverTheirArea) {
  cv::Mat levels(200, 200, CV_8U, cv::Scalar(0));
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      levels(cv::Rect(80 + 8 * c, 80 + 8 * r, 6, 6)).setTo(1 + (r + c) % 3);
  const double sigma = 4.0;
  const cv::Mat plain = EntropyMap(levels, 4, sigma, EntropyMode::kWeighted, false);
  const cv::Mat scaled = EntropyMap(levels, 4, sigma, EntropyMode::kWeighted, true);
  const cv::Point flat(5, 5), square(82, 82);
  ASSERT_GT(plain.at<float>(flat), 0.0f);
  const double area = 200 * 200 - 25 * 36;
  // Normalised by the maximum, a small square's value is the same in both maps.
  EXPECT_FLOAT_EQ(scaled.at<float>(square), plain.at<float>(square));
  EXPECT_NEAR(scaled.at<float>(flat), plain.at<float>(flat) * CV_PI * 9 * sigma * sigma / area,
              1e-6);
}

TEST(EntropyMap, RegionsBelowMinimumSizeGetZero) {
  cv::Mat levels(40, 40, CV_8U, cv::Scalar(0));
  for (int r = 0; r < 40; r += 2)
    for (int c = 0; c < 40; c += 2) levels.at<uchar>(r, c) = 1;  // single-pixel specks
  const cv::Mat e = EntropyMap(levels, 4, 5.0, EntropyMode::kWeighted);
  for (int r = 0; r < 40; r += 2)
    for (int c = 0; c < 40; c += 2) EXPECT_EQ(e.at<float>(r, c), 0.0f);
}

}  // namespace
}  // namespace salsa::saliency

namespace salsa::saliency {
namespace {

TEST(ComputeEntropy, CombinedIsTheNormalisedSumOfTheChannelMaps) {
  cv::Mat small(30, 40, CV_8UC3), bgr;
  cv::randu(small, 0, 256);
  cv::resize(small, bgr, {320, 240}, 0, 0, cv::INTER_NEAREST);
  DetectorOptions o;
  const EntropyMaps e = ComputeEntropy(ToHsv(bgr, o.min_saturation_for_hue), o, true);
  cv::Mat sum = e.channel[0] + e.channel[1] + e.channel[2];
  double mx;
  cv::minMaxLoc(sum, nullptr, &mx);
  ASSERT_GT(mx, 0.0);
  sum /= mx;
  EXPECT_LT(cv::norm(sum, e.combined, cv::NORM_INF), 1e-5);
  // Without channel maps: the same combined map, no channel maps.
  const EntropyMaps lean = ComputeEntropy(ToHsv(bgr, o.min_saturation_for_hue), o, false);
  EXPECT_EQ(cv::norm(lean.combined, e.combined, cv::NORM_INF), 0.0);
  EXPECT_TRUE(lean.channel[0].empty());
}

}  // namespace
}  // namespace salsa::saliency
