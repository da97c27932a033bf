#include "tests/harness/figures/figure_test_util.h"

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

namespace salsa::harness::testing {

bool Near(const cv::Vec3b& px, const cv::Scalar& colour, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(px[k] - static_cast<int>(colour[k])) > tol) return false;
  return true;
}

int TopmostRow(const cv::Mat& img, const cv::Rect& rect, const cv::Scalar& colour, int tol) {
  for (int r = rect.y; r < rect.y + rect.height; ++r)
    for (int c = rect.x; c < rect.x + rect.width; ++c)
      if (Near(img.at<cv::Vec3b>(r, c), colour, tol)) return r;
  return -1;
}

void MaybeDump(const cv::Mat& img, const std::string& name) {
  const char* dir = std::getenv("SALSA_FIGURE_DUMP_DIR");
  if (dir == nullptr || *dir == '\0') return;
  cv::imwrite(std::string(dir) + "/" + name + ".png", img);
}

}  // namespace salsa::harness::testing
