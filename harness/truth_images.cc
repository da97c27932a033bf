#include "harness/truth_images.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/geometry/angles.h"
#include "harness/figures/scan_figure.h"
#include "harness/io/depth_preview.h"

namespace salsa::harness {

cv::Vec3b ObjectIdColour(int id) {
  switch (id) {
    case sim::kNone:
      return {0, 0, 0};
    case sim::kWall:
      return {200, 200, 200};
    case sim::kFloor:
      return {90, 90, 90};
    case sim::kOther:
      return {40, 90, 140};
    default:
      break;
  }
  if (id < 0) return {255, 0, 255};
  // Golden-ratio hue steps: neighbouring indices get far-apart hues.
  const double hue = std::fmod(id * 0.618033988749895, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 230, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

cv::Mat ColourMask(const cv::Mat& ids) {
  CV_Assert(ids.type() == CV_32S);
  cv::Mat out(ids.size(), CV_8UC3);
  for (int r = 0; r < ids.rows; ++r) {
    const int* in = ids.ptr<int>(r);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
    int last = INT32_MIN;
    cv::Vec3b colour;
    for (int c = 0; c < ids.cols; ++c) {
      if (in[c] != last) {
        last = in[c];
        colour = ObjectIdColour(last);
      }
      o[c] = colour;
    }
  }
  return out;
}

nlohmann::ordered_json MaskLegend(const cv::Mat& ids,
                                  const std::vector<sim::FeatureObject>& features) {
  std::set<int> present;
  for (int r = 0; r < ids.rows; ++r) {
    const int* in = ids.ptr<int>(r);
    for (int c = 0; c < ids.cols; ++c) present.insert(in[c]);
  }
  nlohmann::ordered_json legend = nlohmann::ordered_json::array();
  for (int id : present) {
    std::string name;
    if (id >= 0 && id < static_cast<int>(features.size()))
      name = features[id].body_name;
    else if (id == sim::kNone)
      name = "none";
    else if (id == sim::kWall)
      name = "wall";
    else if (id == sim::kFloor)
      name = "floor";
    else
      name = "other";
    const cv::Vec3b c = ObjectIdColour(id);
    legend.push_back({{"id", id}, {"name", name}, {"bgr", {c[0], c[1], c[2]}}});
  }
  return {
      {"encoding", "mask.png colour per object id; id >= 0 indexes the scene's feature_ bodies"},
      {"colours", legend}};
}

cv::Mat DepthMillimetres(const cv::Mat& depth_m) {
  CV_Assert(depth_m.type() == CV_32F);
  cv::Mat out(depth_m.size(), CV_16U);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    auto* o = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double mm = std::isfinite(in[c]) ? std::round(in[c] * 1000.0) : 0.0;
      o[c] = static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  }
  return out;
}

cv::Mat TruthGridImage(const sim::TruthGrid& g) {
  cv::Mat img(g.height, g.width, CV_8U);
  for (int iy = 0; iy < g.height; ++iy) {
    std::uint8_t* row = img.ptr<std::uint8_t>(iy);
    for (int ix = 0; ix < g.width; ++ix) row[ix] = g.Occupied(ix, iy) ? 0 : 254;
  }
  return img;
}

cv::Mat DepthPreview(const cv::Mat& depth_m) {
  return DrawDepthPreview(depth_m);
}

cv::Mat DrawScanOverGrid(const sim::TruthGrid& g, const sim::LaserScan& scan, int s) {
  ScanFigureInput in;
  in.grid = TruthGridImage(g);
  in.cell_m = g.cell_m;
  in.origin_x_m = g.origin_x_m, in.origin_y_m = g.origin_y_m;
  in.px_per_m = s / g.cell_m;
  const sim::Pose2D& p = scan.robot_pose;
  in.robot = {p.x_m, p.y_m, p.theta_rad};
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = p.theta_rad + scan.AngleRad(i);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const double exact = i < scan.truth_ranges_m.size() ? scan.truth_ranges_m[i] : NAN;
    if (std::isfinite(exact))
      in.exact_returns_m.push_back(Eigen::Vector2d(p.x_m, p.y_m) + exact * dir);
    if (std::isfinite(scan.ranges_m[i]))
      in.noisy_returns_m.push_back(Eigen::Vector2d(p.x_m, p.y_m) + scan.ranges_m[i] * dir);
  }
  char title[160];
  std::snprintf(
      title, sizeof title,
      "laser scan at x %.2f m, y %.2f m, heading %.0f deg over the true grid (%.2f m cells)", p.x_m,
      p.y_m, geometry::RadToDeg(p.theta_rad), g.cell_m);
  in.title = title;
  return DrawScanFigure(in);
}

}  // namespace salsa::harness
