#include "core/stereo/row_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/random.h"

namespace salsa::stereo {
namespace {

TEST(RowIndex, QueryFindsExactlyTheBruteForceCandidates) {
  sim::GaussianStream rng(7);
  std::vector<cv::KeyPoint> kps;
  for (int i = 0; i < 800; ++i)
    kps.emplace_back(static_cast<float>(640 * rng.Uniform01()),
                     static_cast<float>(480 * rng.Uniform01()), 3.0f);
  kps.emplace_back(100.0f, 50.0f, 3.0f);  // exactly on a query's boundaries
  const RowIndex index(kps);
  ASSERT_EQ(index.size(), kps.size());
  std::vector<int> got;
  for (int q = 0; q < 300; ++q) {
    const double v = q == 0 ? 51.5 : 480 * rng.Uniform01() - 5;
    const double u_max = q == 0 ? 100.0 : 640 * rng.Uniform01();
    const double u_min = q == 0 ? 100.0 : u_max - 150 * rng.Uniform01();
    index.Query(v, 1.5, u_min, u_max, &got);
    std::vector<int> want;
    for (int i = 0; i < static_cast<int>(kps.size()); ++i) {
      if (std::abs(kps[i].pt.y - v) <= 1.5 && kps[i].pt.x >= u_min && kps[i].pt.x <= u_max)
        want.push_back(i);
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "query " << q;
  }
}

TEST(RowIndex, EmptyIndexFindsNothing) {
  const RowIndex index({});
  std::vector<int> got{1, 2};
  index.Query(10.0, 1.5, 0.0, 100.0, &got);
  EXPECT_TRUE(got.empty());
}

}  // namespace
}  // namespace salsa::stereo
