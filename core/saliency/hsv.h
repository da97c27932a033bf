// HSV conversion (paper §2.2): hue in whole degrees [0, 360) (circular),
// saturation and value in [0, 255].
//
// OpenCV's 8-bit COLOR_BGR2HSV halves the hue (0–180) and _FULL rescales it to
// 0–255; neither is degrees. ToHsv computes the float formulas of cv::cvtColor
// (as on BGR/255 with COLOR_BGR2HSV) directly from the 8-bit pixels and rounds:
//   V = max(B,G,R),  S = round(255 (V − min) / V) (0 when V = 0),
//   H = round(hue in degrees) mod 360 (0 when V = min).
#pragma once

#include <opencv2/core.hpp>

namespace salsa::saliency {

inline constexpr int kHueBins = 360;   // hue values 0..359 (degrees)
inline constexpr int kByteBins = 256;  // saturation and value 0..255

struct HsvImage {
  cv::Mat hue_deg;      // CV_16U, 0..359 degrees; 0 where hue_defined is 0
  cv::Mat sat;          // CV_8U, 0..255
  cv::Mat val;          // CV_8U, 0..255
  cv::Mat hue_defined;  // CV_8U, 255 where sat >= min_saturation_for_hue and max > min, else 0
};

// bgr: CV_8UC3, not empty (asserted). parallel: split the rows with cv::parallel_for_.
HsvImage ToHsv(const cv::Mat& bgr, int min_saturation_for_hue, bool parallel = true);

// Circular distance between two hues in degrees, in [0, 180]; e.g. (355, 5) -> 10.
inline double HueDistanceDeg(double a_deg, double b_deg) {
  double d = a_deg - b_deg;
  d -= 360.0 * static_cast<double>(static_cast<long long>(d / 360.0));
  if (d < 0.0) d = -d;
  return d > 180.0 ? 360.0 - d : d;
}

}  // namespace salsa::saliency
