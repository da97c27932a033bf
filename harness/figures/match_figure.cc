#include "harness/figures/match_figure.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harness/figures/figure_style.h"

namespace salsa::harness {
namespace {

double SquaredDistance(const float* p, const float* q, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double d = static_cast<double>(p[k]) - q[k];
    s += d * d;
  }
  return s;
}

cv::Mat ToBgr(const cv::Mat& img) {
  if (img.empty()) return {};
  cv::Mat out = img;
  if (img.depth() != CV_8U) img.convertTo(out, CV_8U);
  if (out.channels() == 1)
    cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  else if (out.channels() == 4)
    cv::cvtColor(out, out, cv::COLOR_BGRA2BGR);
  assert(out.type() == CV_8UC3);
  return out;
}

}  // namespace

std::vector<std::pair<int, int>> MatchDescriptors(const cv::Mat& a, const cv::Mat& b,
                                                  double ratio) {
  if (a.empty() || b.empty()) return {};
  assert(a.type() == CV_32F && b.type() == CV_32F && a.cols == b.cols);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double ratio2 = ratio * ratio;  // the test on squared distances
  std::vector<int> best_of_b(b.rows, -1);
  std::vector<double> best_d2_of_b(b.rows, kInf);
  for (int i = 0; i < a.rows; ++i) {
    double d1 = kInf, d2 = kInf;
    int j1 = -1;
    for (int j = 0; j < b.rows; ++j) {
      const double d = SquaredDistance(a.ptr<float>(i), b.ptr<float>(j), a.cols);
      if (d < d1)
        d2 = d1, d1 = d, j1 = j;
      else if (d < d2)
        d2 = d;
    }
    const bool passes = b.rows == 1 || d1 < ratio2 * d2;
    if (!passes || d1 >= best_d2_of_b[j1]) continue;  // strict: the lower i wins ties
    best_d2_of_b[j1] = d1;
    best_of_b[j1] = i;
  }
  std::vector<std::pair<int, int>> matches;
  for (int j = 0; j < b.rows; ++j)
    if (best_of_b[j] >= 0) matches.emplace_back(best_of_b[j], j);
  std::sort(matches.begin(), matches.end());
  return matches;
}

cv::Mat DrawMatchPair(const cv::Mat& first_bgr, const std::vector<cv::KeyPoint>& first_kp,
                      const cv::Mat& second_bgr, const std::vector<cv::KeyPoint>& second_kp,
                      const std::vector<std::pair<int, int>>& matches, const std::string& caption) {
  const cv::Mat first = ToBgr(first_bgr), second = ToBgr(second_bgr);
  const int width = std::max(first.cols + second.cols,
                             first.empty() && second.empty() ? kMinMatchFigureWidthPx : 1);
  const int images_h = std::max(first.rows, second.rows);
  cv::Mat img(images_h + kCaptionStripPx, width, CV_8UC3, figure::kWhite);
  if (!first.empty()) first.copyTo(img(cv::Rect(0, 0, first.cols, first.rows)));
  if (!second.empty()) second.copyTo(img(cv::Rect(first.cols, 0, second.cols, second.rows)));
  cv::Mat images = img(cv::Rect(0, 0, width, images_h));  // lines stay out of the caption strip

  const cv::Point2d offset(first.cols, 0);
  for (const auto& k : first_kp)
    cv::circle(images, figure::Fixed(k.pt), 3 << figure::kShift, figure::kKeypoint, 1, cv::LINE_AA,
               figure::kShift);
  for (const auto& k : second_kp)
    cv::circle(images, figure::Fixed(cv::Point2d(k.pt) + offset), 3 << figure::kShift,
               figure::kKeypoint, 1, cv::LINE_AA, figure::kShift);
  const int thickness = matches.size() > kThinLinesAboveMatches ? 1 : 2;
  for (const auto& [i, j] : matches) {
    if (i < 0 || j < 0 || i >= static_cast<int>(first_kp.size()) ||
        j >= static_cast<int>(second_kp.size()))
      continue;
    const cv::Point2d p(first_kp[i].pt), q = cv::Point2d(second_kp[j].pt) + offset;
    figure::DrawPolyline(images, {p, q}, figure::kMatchLine, thickness, false);
    cv::circle(images, figure::Fixed(p), 5 << figure::kShift, figure::kMatchLine, 1, cv::LINE_AA,
               figure::kShift);
    cv::circle(images, figure::Fixed(q), 5 << figure::kShift, figure::kMatchLine, 1, cv::LINE_AA,
               figure::kShift);
  }

  double scale = 0.55;
  int baseline = 0;
  while (scale > 0.3 &&
         cv::getTextSize(caption, figure::kFont, scale, 1, &baseline).width > width - 12)
    scale -= 0.05;
  figure::PutText(img, caption, {6, images_h + kCaptionStripPx - 11}, scale);
  return img;
}

}  // namespace salsa::harness
