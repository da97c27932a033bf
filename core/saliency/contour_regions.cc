#include "core/saliency/contour_regions.h"

#include <cassert>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace salsa::saliency {

ContourRegions FilledContours(const cv::Mat& grey, const cv::Mat& bgr,
                              const DetectorOptions& options) {
  assert(!grey.empty() && grey.type() == CV_8UC1);
  assert(bgr.empty() || (bgr.type() == CV_8UC3 && bgr.size() == grey.size()));
  ContourRegions out;
  out.mask = cv::Mat::zeros(grey.size(), CV_8U);
  cv::Mat edges;
  cv::Canny(options.canny_colour && !bgr.empty() ? bgr : grey, edges, options.canny_low,
            options.canny_high);
  if (options.close_kernel_px > 1) {
    const cv::Mat kernel = cv::getStructuringElement(
        cv::MORPH_RECT, cv::Size(options.close_kernel_px, options.close_kernel_px));
    cv::morphologyEx(edges, edges, cv::MORPH_CLOSE, kernel);
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(
      edges, contours,
      options.contour_levels == ContourLevels::kOuter ? cv::RETR_EXTERNAL : cv::RETR_LIST,
      cv::CHAIN_APPROX_SIMPLE);
  const double max_area = options.max_contour_area_frac * grey.total();
  for (size_t i = 0; i < contours.size(); ++i) {
    const double area = cv::contourArea(contours[i]);
    if (area < options.min_contour_area_px || area > max_area) continue;
    cv::drawContours(out.mask, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
    ++out.count;
    out.contours.push_back(std::move(contours[i]));
  }
  return out;
}

}  // namespace salsa::saliency
