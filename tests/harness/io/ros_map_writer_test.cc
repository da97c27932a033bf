#include "harness/io/ros_map_writer.h"

#include "tests/harness/io/temp_dir_test.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

namespace salsa::harness {
namespace {

// A fresh folder per test, removed afterwards.
class RosMapWriter : public testing::TempDirTest {};

// 3 rows x 4 columns; row 0 (min y) has an occupied cell at column 1.
cv::Mat Grid() {
  cv::Mat g(3, 4, CV_8U, cv::Scalar(kRosUnknown));
  g.row(1).setTo(kRosFree);
  g.at<uchar>(0, 1) = kRosOccupied;
  return g;
}

TEST(FormatRosPgm, WritesTheTopRowMaxYFirst) {
  const std::string pgm = FormatRosPgm(Grid());
  const std::string header = "P5\n4 3\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 12);
  EXPECT_EQ(pgm.substr(0, header.size()), header);
  // The last PGM row is the grid's row 0.
  EXPECT_EQ(static_cast<uchar>(pgm[header.size() + 8 + 1]), kRosOccupied);
  EXPECT_EQ(static_cast<uchar>(pgm[header.size() + 4]), kRosFree);
}

TEST(FormatRosMapYaml, WritesMapServersKeys) {
  EXPECT_EQ(
      FormatRosMapYaml("map.pgm", {.resolution_m = 0.05, .origin_x_m = -1.25, .origin_y_m = 2}),
      "image: map.pgm\n"
      "resolution: 0.05\n"
      "origin: [-1.25, 2, 0.0]\n"
      "negate: 0\n"
      "occupied_thresh: 0.65\n"
      "free_thresh: 0.196\n"
      "mode: trinary\n");
}

TEST_F(RosMapWriter, ThePgmReadsBackAsTheGridFlipped) {
  const cv::Mat grid = Grid();
  WriteRosMap(dir_ / "slam_map.yaml", grid, {.resolution_m = 0.1});
  const cv::Mat pgm = cv::imread((dir_ / "slam_map.pgm").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(pgm.type(), CV_8UC1);
  ASSERT_EQ(pgm.size(), grid.size());
  cv::Mat unflipped;
  cv::flip(pgm, unflipped, 0);
  EXPECT_EQ(cv::norm(unflipped, grid, cv::NORM_INF), 0.0);
  EXPECT_EQ(ReadAll(dir_ / "slam_map.yaml"),
            FormatRosMapYaml("slam_map.pgm", {.resolution_m = 0.1}));
  EXPECT_EQ(Entries(), 2);
}

}  // namespace
}  // namespace salsa::harness
