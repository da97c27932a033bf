#include "harness/metrics/association_metrics.h"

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
  return m;
}

}  // namespace salsa::harness
