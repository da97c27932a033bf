#include "harness/metrics/landmark_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace salsa::harness {

std::map<int, std::string> MajorityLabels(const std::vector<LabelledObservation>& observations) {
  std::map<int, std::map<std::string, int>> votes;
  for (const auto& o : observations) {
    if (o.landmark_id >= 0) ++votes[o.landmark_id][o.truth_object];
  }
  std::map<int, std::string> labels;
  for (const auto& [id, tally] : votes) {
    const std::string* best = nullptr;
    int best_votes = 0;
    // std::map iterates alphabetically, so a strict `>` keeps the first name on ties.
    for (const auto& [label, n] : tally) {
      const bool beats_none =
          best != nullptr && n == best_votes && *best == kNoObject && label != kNoObject;
      if (n > best_votes || beats_none) {
        best = &label;
        best_votes = n;
      }
    }
    labels[id] = *best;
  }
  return labels;
}

LandmarkMetrics ComputeLandmarkMetrics(const std::vector<EstimatedLandmark>& landmarks,
                                       const std::map<std::string, Eigen::Vector2d>& objects) {
  std::vector<const EstimatedLandmark*> by_id;
  by_id.reserve(landmarks.size());
  for (const auto& l : landmarks) by_id.push_back(&l);
  std::sort(by_id.begin(), by_id.end(),
            [](const EstimatedLandmark* a, const EstimatedLandmark* b) { return a->id < b->id; });

  LandmarkMetrics m;
  m.landmarks_mapped = static_cast<int>(landmarks.size());
  std::set<std::string> seen;
  double sum_sq = 0.0, first_sum_sq = 0.0;
  int labelled = 0;
  for (const EstimatedLandmark* l : by_id) {
    LandmarkError e;
    e.id = l->id;
    e.truth_object = l->truth_object;
    if (l->truth_object == kNoObject) {
      e.error_m = std::numeric_limits<double>::quiet_NaN();
      ++m.false_landmarks;
    } else {
      const auto it = objects.find(l->truth_object);
      if (it == objects.end()) {
        throw std::invalid_argument("landmark " + std::to_string(l->id) +
                                    " is labelled with unknown object '" + l->truth_object + "'");
      }
      e.error_m = std::hypot(l->x_m - it->second.x(), l->y_m - it->second.y());
      sum_sq += e.error_m * e.error_m;
      ++labelled;
      e.duplicate = !seen.insert(l->truth_object).second;
      if (e.duplicate) {
        ++m.duplicate_landmarks;
      } else {
        first_sum_sq += e.error_m * e.error_m;
      }
    }
    m.per_landmark.push_back(std::move(e));
  }
  m.objects_mapped = static_cast<int>(seen.size());
  m.landmark_rmse_m =
      labelled > 0 ? std::sqrt(sum_sq / labelled) : std::numeric_limits<double>::quiet_NaN();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  m.object_landmark_rmse_m =
      m.objects_mapped > 0 ? std::sqrt(first_sum_sq / m.objects_mapped) : kNaN;
  const double mapped = m.landmarks_mapped;
  m.false_landmark_frac = mapped > 0 ? m.false_landmarks / mapped : kNaN;
  m.duplicate_landmark_frac = mapped > 0 ? m.duplicate_landmarks / mapped : kNaN;
  return m;
}

}  // namespace salsa::harness
