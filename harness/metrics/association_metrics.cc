#include "harness/metrics/association_metrics.h"

#include <limits>
#include <set>
#include <stdexcept>

namespace salsa::harness {

AssociationMetrics ComputeAssociationMetrics(const std::vector<LabelledObservation>& observations,
                                             const std::map<int, std::string>& labels) {
  AssociationMetrics m;
  std::set<int> created;
  for (const auto& o : observations) {
    if (o.landmark_id < 0) {
      ++m.unassociated_observations;
      continue;
    }
    const auto it = labels.find(o.landmark_id);
    if (it == labels.end()) {
      throw std::invalid_argument("no truth label for landmark " + std::to_string(o.landmark_id));
    }
    if (created.insert(o.landmark_id).second) {
      ++m.landmark_initialisations;
    } else if (o.truth_object == it->second) {
      ++m.correct_associations;
    } else {
      ++m.association_errors;
    }
  }
  const int associations = m.correct_associations + m.association_errors;
  m.association_error_frac = associations > 0
                                 ? static_cast<double>(m.association_errors) / associations
                                 : std::numeric_limits<double>::quiet_NaN();
  return m;
}

int TwinConfusions(const std::vector<LabelledObservation>& observations,
                   const std::map<int, std::string>& landmark_labels) {
  constexpr std::string_view kTwin = "_twin";
  auto twins = [&](const std::string& a, const std::string& b) {
    return (a.size() == b.size() + kTwin.size() && a.ends_with(kTwin) && a.starts_with(b)) ||
           (b.size() == a.size() + kTwin.size() && b.ends_with(kTwin) && b.starts_with(a));
  };
  int n = 0;
  for (const auto& o : observations) {
    if (o.landmark_id < 0) continue;
    const auto it = landmark_labels.find(o.landmark_id);
    if (it != landmark_labels.end() && twins(o.truth_object, it->second)) ++n;
  }
  return n;
}

}  // namespace salsa::harness
