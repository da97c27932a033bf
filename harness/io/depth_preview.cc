#include "harness/io/depth_preview.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/io/caption_strip.h"
#include "harness/io/colour_bar.h"

namespace salsa::harness {
namespace {

ColourScale DepthScale() {
  ColourScale s;
  s.lo = 0.0, s.hi = kDepthPreviewMaxM;
  s.unit = "m";
  s.colormap = cv::COLORMAP_TURBO;
  s.ticks = {0.0, 2.0, 4.0, 6.0, 8.0, 10.0};
  return s;
}

bool HasDepth(float d) {
  return std::isfinite(d) && d > 0.0f;
}

}  // namespace

cv::Vec3b DepthPreviewColour(float d) {
  return HasDepth(d) ? ScaleColour(DepthScale(), d) : cv::Vec3b(0, 0, 0);
}

cv::Mat DrawDepthPreview(const cv::Mat& depth_m) {
  CV_Assert(depth_m.empty() || depth_m.type() == CV_32F);
  const ColourScale scale = DepthScale();
  // One lookup: level 0..255 over [0, max], then the colour map.
  cv::Mat levels(depth_m.size(), CV_8U), valid(depth_m.size(), CV_8U);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    uchar* l = levels.ptr<uchar>(r);
    uchar* v = valid.ptr<uchar>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      v[c] = HasDepth(in[c]) ? 255 : 0;
      l[c] = v[c] ? static_cast<uchar>(
                        std::lround(std::clamp(in[c] / kDepthPreviewMaxM, 0.0, 1.0) * 255.0))
                  : 0;
    }
  }
  cv::Mat coloured = cv::Mat::zeros(depth_m.size(), CV_8UC3);
  if (!depth_m.empty()) {
    cv::Mat mapped;
    cv::applyColorMap(levels, mapped, scale.colormap);
    mapped.copyTo(coloured, valid);
  }
  const int height = std::max(depth_m.rows, kMinDepthPreviewHeightPx);
  constexpr int kNoDepthRowPx = 30;
  const cv::Mat bar = VerticalColourBar(scale, height - kNoDepthRowPx,
                                        {"depth (m)", "TURBO, 0-10 m", "> 10 m: as 10 m"});
  cv::Mat out(height, depth_m.cols + bar.cols, CV_8UC3, cv::Scalar::all(255));
  if (!depth_m.empty()) coloured.copyTo(out(cv::Rect(0, 0, depth_m.cols, depth_m.rows)));
  bar.copyTo(out(cv::Rect(depth_m.cols, 0, bar.cols, bar.rows)));
  const cv::Point swatch(depth_m.cols + 10, height - kNoDepthRowPx + 8);
  cv::rectangle(out, cv::Rect(swatch, cv::Size(18, 14)), cv::Scalar::all(0), cv::FILLED);
  PutCaptionText(out, "no depth", {swatch.x + 24, swatch.y + 12}, 0.42);
  return out;
}

}  // namespace salsa::harness
