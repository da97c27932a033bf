// Closed outlines (paper §2.1, Fig. 2b): Canny, a morphological close, contours
// (outer only, or every level: DetectorOptions::contour_levels) filled, kept when
// their area is inside the bounds.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/saliency/detector_options.h"

namespace salsa::saliency {

struct ContourRegions {
  cv::Mat mask;   // CV_8U, grey's size; 255 inside every kept filled contour
  int count = 0;  // kept contours
  std::vector<std::vector<cv::Point>> contours;  // the kept contours, image pixels
};

// grey: CV_8UC1, not empty. Area is cv::contourArea of the contour, kept when
// min_contour_area_px <= area <= max_contour_area_frac × image area.
// contour_levels kOuter: RETR_EXTERNAL (the paper); kAll: RETR_LIST, so an outline
// nested inside another (a poster on a wall whose outline closed) is kept too.
// bgr (CV_8UC3, grey's size, or empty): the edges' image under canny_colour.
ContourRegions FilledContours(const cv::Mat& grey, const cv::Mat& bgr,
                              const DetectorOptions& options);

}  // namespace salsa::saliency
