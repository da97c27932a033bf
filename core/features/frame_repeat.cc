#include "core/features/frame_repeat.h"

namespace salsa::features {

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  if (a.empty()) return true;
  if (a.data == b.data && a.step == b.step) return true;
  return cv::norm(a, b, cv::NORM_INF) == 0.0;
}

bool RepeatedFrameCheck::IsRepeat(const cv::Mat& left, const cv::Mat& right) {
  const bool repeat = !left_.empty() && SameImage(left, left_) && SameImage(right, right_);
  if (!repeat) {
    left.copyTo(left_);
    right.copyTo(right_);
  }
  return repeat;
}

}  // namespace salsa::features
