#include "harness/io/caption_strip.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace salsa::harness {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kPadPx = 8;
constexpr double kTitleScale = 0.55, kLineScale = 0.45, kMinScale = 0.32;
constexpr int kTitleRowPx = 24, kLineRowPx = 18;

// The largest scale up to `scale` (down to kMinScale) at which `text` fits `width`.
double FittingScale(const std::string& text, double scale, int width) {
  while (scale > kMinScale && CaptionTextWidth(text, scale) > width) scale -= 0.02;
  return std::max(scale, kMinScale);
}

}  // namespace

int CaptionTextWidth(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

void PutCaptionText(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                    const cv::Scalar& colour) {
  cv::putText(img, text, origin, kFont, scale, cv::Scalar::all(255), 3, cv::LINE_AA);
  cv::putText(img, text, origin, kFont, scale, colour, 1, cv::LINE_AA);
}

int CaptionStripHeight(int lines) {
  return kTitleRowPx + kLineRowPx * lines + 6;
}

int CaptionStripWidth(const std::string& title, const std::vector<std::string>& lines) {
  int w = CaptionTextWidth(title, kTitleScale);
  for (const auto& l : lines) w = std::max(w, CaptionTextWidth(l, kLineScale));
  return w + 2 * kPadPx;
}

cv::Mat CaptionStrip(const std::string& title, const std::vector<std::string>& lines, int width) {
  width = std::max(width, 1);
  const int height = CaptionStripHeight(static_cast<int>(lines.size()));
  cv::Mat img(height, width, CV_8UC3, cv::Scalar::all(255));
  const int room = width - 2 * kPadPx;
  PutCaptionText(img, title, {kPadPx, 18}, FittingScale(title, kTitleScale, room));
  for (size_t i = 0; i < lines.size(); ++i) {
    const int y = kTitleRowPx + kLineRowPx * static_cast<int>(i) + 13;
    PutCaptionText(img, lines[i], {kPadPx, y}, FittingScale(lines[i], kLineScale, room));
  }
  return img;
}

cv::Mat StackVertically(const std::vector<cv::Mat>& pictures) {
  int width = 0, height = 0;
  for (const auto& p : pictures) {
    if (p.empty()) continue;
    width = std::max(width, p.cols);
    height += p.rows;
  }
  cv::Mat out(std::max(height, 1), std::max(width, 1), CV_8UC3, cv::Scalar::all(255));
  int y = 0;
  for (const auto& p : pictures) {
    if (p.empty()) continue;
    cv::Mat bgr = p;
    if (p.type() == CV_8UC1) cv::cvtColor(p, bgr, cv::COLOR_GRAY2BGR);
    CV_Assert(bgr.type() == CV_8UC3);
    bgr.copyTo(out(cv::Rect(0, y, bgr.cols, bgr.rows)));
    y += bgr.rows;
  }
  return out;
}

}  // namespace salsa::harness
