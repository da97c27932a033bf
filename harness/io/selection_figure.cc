#include "harness/io/selection_figure.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace salsa::harness {
namespace {

const cv::Scalar kKept(60, 220, 60), kDropped(40, 40, 230), kDroppedText(100, 100, 255);
constexpr double kLabelScale = 0.42;

void Outline(cv::Mat& img, const cv::Mat& mask, const cv::Scalar& colour) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(img, contours, -1, colour, 2);
}

long Overlap(const cv::Rect& r, const std::vector<cv::Rect>& used) {
  long a = 0;
  for (const auto& u : used) a += (r & u).area();
  return a;
}

}  // namespace

std::string CandidateLabel(const saliency::ScoredCandidate& c) {
  char buf[64];
  if (c.ratio > 99.0) {
    std::snprintf(buf, sizeof buf, "%.2f/%.2f r>99", c.s_in, c.s_out);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f/%.2f r=%.1f", c.s_in, c.s_out, c.ratio);
  }
  return buf;
}

std::vector<cv::Rect> PlaceCandidateLabels(const std::vector<cv::Rect>& boxes,
                                           const std::vector<cv::Size>& sizes, cv::Size image) {
  const cv::Rect bounds(0, 0, image.width, image.height);
  std::vector<cv::Rect> used;
  for (size_t i = 0; i < boxes.size() && i < sizes.size(); ++i) {
    const cv::Rect& b = boxes[i];
    const cv::Size s = sizes[i];
    const cv::Rect tries[] = {{b.x, b.y - s.height - 2, s.width, s.height},
                              {b.x + b.width - s.width, b.y - s.height - 2, s.width, s.height},
                              {b.x + 2, b.y + 2, s.width, s.height},
                              {b.x, b.y + b.height + 2, s.width, s.height},
                              {b.x + b.width - s.width, b.y + b.height + 2, s.width, s.height}};
    cv::Rect best = tries[0];
    long best_cost = std::numeric_limits<long>::max();
    for (cv::Rect r : tries) {
      r.x = std::clamp(r.x, 0, std::max(0, image.width - r.width));
      r.y = std::clamp(r.y, 0, std::max(0, image.height - r.height));
      const long cost = Overlap(r, used) + 1000L * (r.area() - (r & bounds).area());
      if (cost < best_cost) best_cost = cost, best = r;
      if (cost == 0) break;
    }
    used.push_back(best);
  }
  return used;
}

StageCaption SelectionCaption(const saliency::DetectionResult& r,
                              const saliency::DetectorOptions& o) {
  StageCaption c;
  c.title = "Fig. 15  candidates kept by saliency contrast (Sec. 4.2), over the saliency map";
  char ring[160], kept[200], counts[120];
  std::snprintf(
      ring, sizeof ring,
      "label s_in/s_out r=ratio: mean saliency inside the candidate / in the %d px ring around it",
      o.ring_px);
  std::snprintf(kept, sizeof kept,
                "green outline: kept, s_in >= %.2f x s_out (min_contrast_ratio) and s_in >= %.2f "
                "(min_saliency)",
                o.min_contrast_ratio, o.min_saliency);
  std::snprintf(counts, sizeof counts, "red outline: dropped.  %d candidates, %d kept",
                r.num_candidates, r.num_selected);
  c.lines = {ring, kept, counts};
  c.scale.ticks = {0.0, 0.25, 0.5, 0.75, 1.0};
  c.scale_caption = "saliency (the grey background)";
  return c;
}

cv::Mat DrawSelectionFigure(const saliency::DetectionResult& r, const cv::Mat& saliency,
                            const saliency::DetectorOptions& o) {
  cv::Mat grey, img;
  saliency.convertTo(grey, CV_8U, 255.0);
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  std::vector<cv::Rect> boxes;
  std::vector<cv::Size> sizes;
  std::vector<std::string> labels;
  std::vector<int> text_heights;
  for (const auto& c : r.candidates) {
    Outline(img, saliency::FullImageMask(c.mask, c.bbox, saliency.size()),
            c.selected ? kKept : kDropped);
    labels.push_back(CandidateLabel(c));
    int baseline = 0;
    const cv::Size s =
        cv::getTextSize(labels.back(), cv::FONT_HERSHEY_SIMPLEX, kLabelScale, 1, &baseline);
    boxes.push_back(c.bbox);
    sizes.push_back({s.width + 2, s.height + baseline + 2});
    text_heights.push_back(s.height);
  }
  const std::vector<cv::Rect> placed = PlaceCandidateLabels(boxes, sizes, img.size());
  for (size_t i = 0; i < placed.size(); ++i) {
    const cv::Point at(placed[i].x + 1, placed[i].y + 1 + text_heights[i]);
    // On a dark box, legible over any grey.
    cv::rectangle(img, placed[i], cv::Scalar::all(25), cv::FILLED);
    const cv::Scalar colour = r.candidates[i].selected ? kKept : kDroppedText;
    cv::putText(img, labels[i], at, cv::FONT_HERSHEY_SIMPLEX, kLabelScale, colour, 1, cv::LINE_AA);
  }
  return StageFigure(img, SelectionCaption(r, o));
}

}  // namespace salsa::harness
