// Closed outlines (paper §2.1, Fig. 2b): Canny, a morphological close, outer
// contours (RETR_EXTERNAL) filled, kept when their area is inside the bounds.
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detector_options.h"

namespace salsa::saliency {

struct ContourRegions {
  cv::Mat mask;   // CV_8U, grey's size; 255 inside every kept filled contour
  int count = 0;  // kept contours
};

// grey: CV_8UC1, not empty. Area is cv::contourArea of the outer contour, kept when
// min_contour_area_px <= area <= max_contour_area_frac × image area.
ContourRegions FilledContours(const cv::Mat& grey, const DetectorOptions& options);

}  // namespace salsa::saliency
