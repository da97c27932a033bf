#include "harness/figures/map_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/figures/axes.h"
#include "harness/figures/figure_style.h"
#include "tests/harness/figures/figure_test_util.h"

namespace salsa::harness {
namespace {

using testing::Near;

// A 10 m × 10 m room at 0.1 m cells, origin (0, 0): free inside, walls in the
// outermost cells, and a short inner wall at row 20 (y 2.0–2.1 m), columns
// 30–40 — near the bottom of the room, so north-up puts it low in the image.
cv::Mat Room() {
  cv::Mat g(100, 100, CV_8U, cv::Scalar(254));
  cv::rectangle(g, cv::Rect(0, 0, 100, 100), cv::Scalar(0), 1);
  g(cv::Rect(30, 20, 11, 1)).setTo(0);
  g(cv::Rect(80, 80, 10, 10)).setTo(205);  // an unknown patch
  return g;
}

std::vector<geometry::Pose2> Square(double lo, double hi) {
  return {{lo, lo, 0.0}, {hi, lo, M_PI / 2}, {hi, hi, M_PI}, {lo, hi, -M_PI / 2}, {lo, lo, 0.0}};
}

MapFigureInput RoomInput() {
  MapFigureInput in;
  in.built_grid = Room();
  in.cell_m = 0.1;
  in.truth_path = Square(2.0, 8.0);
  in.estimated_path = Square(2.4, 7.6);
  MapLandmark l;
  l.id = 3;
  l.position_m = {5.0, 5.0};
  l.covariance << 0.25 * 0.25, 0.0, 0.0, 0.1 * 0.1;
  l.truth_position_m = Eigen::Vector2d(5.2, 5.1);
  in.landmarks.push_back(l);
  in.truth_objects = {{5.2, 5.1}};
  in.title = "room";
  return in;
}

cv::Vec3b PixelAt(const cv::Mat& img, const MapFigureLayout& L, Eigen::Vector2d p) {
  const cv::Point2d px = L.ToPixel(p);
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(px.y)),
                           static_cast<int>(std::lround(px.x)));
}

TEST(MapFigure, SizeFollowsScaleAndExtent) {
  MapFigureInput in = RoomInput();
  const MapFigureLayout l60 = LayoutMapFigure(in);
  // Extent [0, 10] m grown by 0.5 m each side: 11 m at 60 px/m.
  EXPECT_EQ(l60.map_rect.width, 660);
  EXPECT_EQ(l60.map_rect.height, 660);
  EXPECT_DOUBLE_EQ(l60.min_x_m, -0.5);
  EXPECT_DOUBLE_EQ(l60.max_y_m, 10.5);
  const cv::Mat img60 = DrawMapFigure(in);
  EXPECT_EQ(img60.size(), l60.image_size);
  EXPECT_EQ(img60.type(), CV_8UC3);
  EXPECT_GE(img60.rows, 660);

  in.px_per_m = 30;
  const cv::Mat img30 = DrawMapFigure(in);
  EXPECT_EQ(LayoutMapFigure(in).map_rect.width, 330);
  EXPECT_EQ(img60.cols - img30.cols, 330);  // the legend panel does not change

  in.px_per_m = 60;
  in.dead_reckoning_path = {{1.0, 1.0, 0.0}, {12.0, 1.0, 0.0}};  // leaves the grid: the map grows
  EXPECT_EQ(LayoutMapFigure(in).map_rect.width, 780);
  EXPECT_EQ(LayoutMapFigure(in).map_rect.height, 660);
}

TEST(MapFigure, ATruthPathPointHasTheTruthColour) {
  const MapFigureInput in = RoomInput();
  const cv::Mat img = DrawMapFigure(in);
  const MapFigureLayout L = LayoutMapFigure(in);
  testing::MaybeDump(img, "map_figure_room");
  EXPECT_TRUE(Near(PixelAt(img, L, {5.0, 2.0}), figure::kTruth, 30)) << PixelAt(img, L, {5.0, 2.0});
  EXPECT_TRUE(Near(PixelAt(img, L, {8.0, 4.0}), figure::kTruth, 30));
  EXPECT_TRUE(Near(PixelAt(img, L, {5.0, 7.6}), figure::kEstimate, 30));
}

TEST(MapFigure, OccupiedCellsAreDarkAndNorthIsUp) {
  const MapFigureInput in = RoomInput();
  const cv::Mat img = DrawMapFigure(in);
  const MapFigureLayout L = LayoutMapFigure(in);
  // Cell centres: the inner wall's cell (row 20, col 35) at (3.55, 2.05).
  const cv::Vec3b wall = PixelAt(img, L, {3.55, 2.05});
  EXPECT_LT(wall[0] + wall[1] + wall[2], 3 * 60) << wall;
  const cv::Vec3b outer = PixelAt(img, L, {0.05, 5.05});
  EXPECT_LT(outer[0] + outer[1] + outer[2], 3 * 60) << outer;
  // Its mirror image about the room's middle is free, i.e. the grid is not flipped.
  const cv::Vec3b mirror = PixelAt(img, L, {3.55, 7.95});
  EXPECT_GT(mirror[0] + mirror[1] + mirror[2], 3 * 240) << mirror;
  const cv::Vec3b unknown = PixelAt(img, L, {8.55, 8.55});
  EXPECT_TRUE(Near(unknown, cv::Scalar(205, 205, 205), 5)) << unknown;
}

TEST(MapFigure, ADoubledWallShowsBuiltBlackBesideTruthBlue) {
  MapFigureInput in = RoomInput();
  in.truth_path.clear(), in.estimated_path.clear(), in.landmarks.clear(), in.truth_objects.clear();
  // The truth grid has a finer cell and its wall at column 0 sits 0.3 m to the
  // right of where the robot built it: x 0.3–0.35 instead of 0–0.1.
  in.truth_grid = cv::Mat(200, 200, CV_8U, cv::Scalar(254));
  in.truth_grid.col(6).setTo(0);
  in.truth_cell_m = 0.05;
  const cv::Mat img = DrawMapFigure(in);
  const MapFigureLayout L = LayoutMapFigure(in);
  // y 5.05, not 5.0: off the light grid line at the 5 m tick.
  const cv::Vec3b built = PixelAt(img, L, {0.05, 5.05});
  const cv::Vec3b truth = PixelAt(img, L, {0.325, 5.05});
  EXPECT_TRUE(Near(built, figure::kBlack, 5)) << built;
  EXPECT_GT(truth[0], truth[2] + 80) << truth;  // blue, not grey
  EXPECT_GT(truth[0], 150) << truth;            // over free, so light
}

TEST(MapFigure, TheEllipseReachesTwoSigmaAlongTheMajorAxis) {
  const MapFigureInput in = RoomInput();
  const cv::Mat img = DrawMapFigure(in);
  const MapFigureLayout L = LayoutMapFigure(in);
  // σ_x = 0.25 m: the ellipse crosses the x axis at 5 ± 0.5 m; σ_y = 0.1 m: at y 5 ± 0.2 m.
  const auto near_in_3x3 = [&](Eigen::Vector2d p) {
    const cv::Point2d c = L.ToPixel(p);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (Near(img.at<cv::Vec3b>(std::lround(c.y) + dy, std::lround(c.x) + dx), figure::kLandmark,
                 70))
          return true;
    return false;
  };
  EXPECT_TRUE(near_in_3x3({4.5, 5.0}));
  EXPECT_TRUE(near_in_3x3({5.0, 5.2}));
  EXPECT_TRUE(near_in_3x3({5.0, 4.8}));
  EXPECT_FALSE(near_in_3x3({5.0, 5.45}));  // not the x semi-axis in y: the axes are not swapped
}

int DarkPixels(const cv::Mat& img, const cv::Rect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p[0] + p[1] + p[2] < 3 * 120) ++n;
    }
  return n;
}

TEST(MapFigure, TheMapLeavesMarginsForItsAxesAndTheirLabelsAreDrawnThere) {
  const MapFigureInput in = RoomInput();
  const MapFigureLayout L = LayoutMapFigure(in);
  EXPECT_EQ(L.map_rect.x, figure::kAxisLeftPx);
  EXPECT_GE(L.image_size.height, L.map_rect.y + L.map_rect.height + figure::kAxisBottomPx);
  const cv::Mat img = DrawMapFigure(in);
  const cv::Rect below(L.map_rect.x, L.map_rect.y + L.map_rect.height, L.map_rect.width,
                       figure::kAxisBottomPx);
  const cv::Rect left(0, L.map_rect.y, figure::kAxisLeftPx, L.map_rect.height);
  EXPECT_GT(DarkPixels(img, below), 200);  // tick labels -0 … 10 and "x (m)"
  EXPECT_GT(DarkPixels(img, left), 200);
  // A tick mark under the map at x = 0, 5 and 10 m (ticks every metre at 60 px/m).
  for (double x : {0.0, 5.0, 10.0}) {
    const int u = static_cast<int>(std::lround(L.ToPixel({x, 0.0}).x));
    EXPECT_TRUE(
        Near(img.at<cv::Vec3b>(L.map_rect.y + L.map_rect.height + 2, u), figure::kBlack, 60))
        << x;
  }
  // And no text under the legend panel's part of the bottom margin is needed: the
  // margin right of the map stays white.
  const cv::Rect right_of(L.map_rect.x + L.map_rect.width + 1, L.map_rect.y + L.map_rect.height + 5,
                          5, 20);
  EXPECT_EQ(DarkPixels(img, right_of), 0);
}

TEST(MapFigure, TheOriginMarkerIsAtTheWorldOrigin) {
  MapFigureInput in;
  in.truth_path = Square(-2.0, 2.0);  // around the origin, nothing drawn on it
  in.title = "origin";
  const MapFigureLayout L = LayoutMapFigure(in);
  const cv::Mat img = DrawMapFigure(in);
  testing::MaybeDump(img, "map_figure_origin");
  EXPECT_TRUE(Near(PixelAt(img, L, {0.0, 0.0}), figure::kOrigin, 60))
      << PixelAt(img, L, {0.0, 0.0});
  const cv::Point2d o = L.ToPixel({0.0, 0.0});
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(std::lround(o.y), std::lround(o.x) + 7), figure::kOrigin, 60));
  EXPECT_FALSE(Near(PixelAt(img, L, {1.0, 1.0}), figure::kOrigin, 60));

  in.truth_path = Square(2.0, 4.0);  // the origin is outside: no marker anywhere near (2, 2)
  const MapFigureLayout far = LayoutMapFigure(in);
  EXPECT_GT(far.min_x_m, 0.0);
  const cv::Mat none = DrawMapFigure(in);
  EXPECT_EQ(
      DarkPixels(none, {far.map_rect.x + 2, far.map_rect.y + far.map_rect.height - 12, 10, 10}), 0);
}

TEST(MapFigure, TwoLandmarksAtTheSameSpotGetLabelsThatDoNotOverlap) {
  MapFigureInput in = RoomInput();
  MapLandmark twin = in.landmarks[0];
  twin.id = 4;
  twin.label = "L4 landscape";
  in.landmarks[0].label = "L3 poster";
  in.landmarks.push_back(twin);
  MapLandmark unnamed = twin;
  unnamed.id = 13, unnamed.label.clear(), unnamed.truth_position_m.reset();
  in.landmarks.push_back(unnamed);
  const MapFigureLayout L = LayoutMapFigure(in);
  const auto placed = PlaceLandmarkLabels(in, L);
  ASSERT_EQ(placed.size(), 3u);
  const cv::Point2d dot = L.ToPixel({5.0, 5.0});
  for (size_t i = 0; i < placed.size(); ++i) {
    EXPECT_EQ(placed[i].box & L.map_rect, placed[i].box) << i;
    EXPECT_FALSE(placed[i].box.contains({static_cast<int>(dot.x), static_cast<int>(dot.y)})) << i;
    for (size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_TRUE((placed[i].box & placed[j].box).empty()) << i << j;
  }
  testing::MaybeDump(DrawMapFigure(in), "map_figure_labels");
}

TEST(MapFigure, AFalseLandmarkAddsALegendLine) {
  MapFigureInput named = RoomInput();
  named.landmarks[0].label = "L3 poster";
  MapFigureInput both = named;
  MapLandmark unnamed = named.landmarks[0];
  unnamed.id = 13, unnamed.label.clear(), unnamed.position_m = {3.0, 6.0};
  both.landmarks.push_back(unnamed);
  // The legend panel's text reaches lower with the "L7: a false landmark" entry.
  const auto lowest_dark_row = [](const MapFigureInput& in) {
    const MapFigureLayout L = LayoutMapFigure(in);
    const cv::Mat img = DrawMapFigure(in);
    const int x0 = L.map_rect.x + L.map_rect.width + 12;
    int lowest = -1;
    for (int y = L.map_rect.y; y < img.rows; ++y)
      if (DarkPixels(img, {x0, y, img.cols - x0 - 12, 1}) > 0) lowest = y;
    return lowest;
  };
  EXPECT_GT(lowest_dark_row(both), lowest_dark_row(named) + 30);  // two lines of 20 px
}

TEST(MapFigure, EmptyInputGivesAValidImage) {
  const cv::Mat img = DrawMapFigure(MapFigureInput{});
  EXPECT_FALSE(img.empty());
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.size(), LayoutMapFigure(MapFigureInput{}).image_size);
}

TEST(MapFigure, NonFiniteAndWildValuesDoNotCrash) {
  MapFigureInput in = RoomInput();
  in.estimated_path.push_back({NAN, 1.0, 0.0});
  in.estimated_path.push_back({3.0, 3.0, NAN});
  in.dead_reckoning_path = {{1e9, -1e9, 0.0}, {1.0, 1.0, 0.0}};
  MapLandmark bad;
  bad.position_m = {NAN, 2.0};
  in.landmarks.push_back(bad);
  MapLandmark huge;
  huge.position_m = {4.0, 4.0};
  huge.covariance << 1e12, 0, 0, -1.0;  // not PSD either
  in.landmarks.push_back(huge);
  in.loop_closures = {{NAN, NAN}, {3.0, 3.0}};
  in.title = std::string(400, 'x');
  const MapFigureLayout L = LayoutMapFigure(in);
  EXPECT_LE(std::max(L.map_rect.width, L.map_rect.height), kMaxMapSidePx);
  const cv::Mat img = DrawMapFigure(in);
  EXPECT_EQ(img.size(), L.image_size);
}

TEST(MapFigure, IsDeterministic) {
  MapFigureInput in = RoomInput();
  in.loop_closures = {{2.0, 2.0}};
  in.dead_reckoning_path = Square(1.5, 8.5);
  const cv::Mat a = DrawMapFigure(in), b = DrawMapFigure(in);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace salsa::harness
