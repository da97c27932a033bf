#include "harness/figures/label_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace salsa::harness::figure {
namespace {

// Directions (dx, dy) in image axes, the order they are tried in.
constexpr int kDirections[8][2] = {{1, 1},   {1, 0},  {1, -1}, {0, -1},
                                   {-1, -1}, {-1, 0}, {-1, 1}, {0, 1}};

// The label's box in direction (dx, dy) at `gap` pixels from the anchor.
cv::Rect BoxAt(const cv::Point2d& a, const cv::Size& s, int dx, int dy, int gap) {
  const double x = dx > 0 ? a.x + gap : dx < 0 ? a.x - gap - s.width : a.x - s.width / 2.0;
  const double y = dy > 0 ? a.y + gap : dy < 0 ? a.y - gap - s.height : a.y - s.height / 2.0;
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), s.width, s.height};
}

long Overlap(const cv::Rect& box, const std::vector<cv::Rect>& used) {
  long area = 0;
  for (const auto& u : used) area += (box & u).area();
  return area;
}

}  // namespace

std::vector<PlacedLabel> PlaceLabels(const std::vector<LabelRequest>& requests,
                                     const cv::Rect& bounds,
                                     const std::vector<cv::Rect>& reserved) {
  std::vector<cv::Rect> used = reserved;
  std::vector<PlacedLabel> out;
  out.reserve(requests.size());
  for (const auto& q : requests) {
    PlacedLabel best;
    long best_cost = std::numeric_limits<long>::max();
    const bool finite = std::isfinite(q.anchor.x) && std::isfinite(q.anchor.y) &&
                        std::abs(q.anchor.x) < 1e7 && std::abs(q.anchor.y) < 1e7;
    for (int ring = 0; finite && ring < kLabelRings && best_cost > 0; ++ring) {
      for (const auto& d : kDirections) {
        const cv::Rect box =
            BoxAt(q.anchor, q.size, d[0], d[1], kLabelGapPx + ring * kLabelRingStepPx);
        // Outside the bounds costs more than any overlap, so it is the last resort.
        const long outside = box.area() - (box & bounds).area();
        const long cost = Overlap(box, used) + outside * 1000L;
        if (cost < best_cost) best_cost = cost, best = {box, ring > 0};
        if (cost == 0) break;
      }
    }
    used.push_back(best.box);
    out.push_back(best);
  }
  return out;
}

cv::Point2d NearestPointOnBox(const cv::Rect& box, const cv::Point2d& a) {
  return {std::clamp(a.x, static_cast<double>(box.x), static_cast<double>(box.x + box.width - 1)),
          std::clamp(a.y, static_cast<double>(box.y), static_cast<double>(box.y + box.height - 1))};
}

}  // namespace salsa::harness::figure
