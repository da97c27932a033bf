// RepeatedFrameCheck: a frozen camera (a driver that hands on its last buffer
// again) gives a stereo pair identical, pixel for pixel, to the one before.
// Such a pair holds no new measurement: updating the filter with it again
// would count the same observation twice while the robot moves on.
#pragma once

#include <opencv2/core.hpp>

namespace salsa::features {

class RepeatedFrameCheck {
 public:
  // True when (left, right) equals, pixel for pixel, the pair given last;
  // either way the pair is kept for the next call (a copy: the caller may
  // reuse its buffers).
  bool IsRepeat(const cv::Mat& left, const cv::Mat& right);

 private:
  cv::Mat left_, right_;
};

// True when a and b have the same size and type and every element is equal.
bool SameImage(const cv::Mat& a, const cv::Mat& b);

}  // namespace salsa::features
