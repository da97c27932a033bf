#include "core/stereo/right_features.h"

#include <cassert>
#include <cmath>

namespace salsa::stereo {

RightFeatures ComputeRightFeatures(const cv::Mat& right_grey, const features::SiftOptions& sift) {
  RightFeatures out;
  features::DetectSift(right_grey, sift, &out.keypoints, &out.descriptors);
  return out;
}

cv::Rect RightSearchRegion(const std::vector<cv::Rect>& left_boxes, cv::Size image,
                           double max_disparity_px, int margin_px) {
  if (left_boxes.empty()) return {};
  cv::Rect u = left_boxes.front();
  for (const cv::Rect& b : left_boxes) u |= b;
  const int reach = static_cast<int>(std::ceil(max_disparity_px));
  cv::Rect r(u.x - reach - margin_px, u.y - margin_px, u.width + reach + 2 * margin_px,
             u.height + 2 * margin_px);
  return r & cv::Rect(0, 0, image.width, image.height);
}

RightFeatures ComputeRightFeatures(const cv::Mat& right_grey, const cv::Rect& region,
                                   const features::SiftOptions& sift) {
  assert(!right_grey.empty() && right_grey.type() == CV_8UC1);
  const cv::Rect r = region & cv::Rect(0, 0, right_grey.cols, right_grey.rows);
  if (r.width < 16 || r.height < 16) {
    RightFeatures none;
    none.descriptors.create(0, 128, CV_32F);
    return none;
  }
  RightFeatures out = ComputeRightFeatures(right_grey(r), sift);
  for (cv::KeyPoint& k : out.keypoints) {
    k.pt.x += static_cast<float>(r.x);
    k.pt.y += static_cast<float>(r.y);
  }
  return out;
}

}  // namespace salsa::stereo
