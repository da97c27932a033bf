// Data-association quality: did each observation go to the landmark of the
// object it actually saw?
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/metrics/landmark_metrics.h"

namespace salsa::harness {

struct AssociationMetrics {
  int correct_associations = 0;       // associations whose truth_object == label(landmark)
  int association_errors = 0;         // associations whose truth_object != label(landmark)
  int landmark_initialisations = 0;   // observations that created their landmark
  int unassociated_observations = 0;  // observations with landmark_id < 0
  // association_errors / (correct_associations + association_errors); NaN with none.
  double association_error_frac = 0.0;
};

// Counts over the observations in filter order. The first observation of each
// landmark id created that landmark; it is an initialisation, not an
// association, and is counted in neither correct nor errors (it still votes in
// the label). Every later observation with landmark_id >= 0 is an association:
//   correct  when observation.truth_object == labels[landmark_id]   (kNoObject
//            == kNoObject counts as correct: a non-object landmark re-observed
//            as a non-object; false_landmarks scores such landmarks),
//   error    otherwise.
// `labels` is normally MajorityLabels(observations); throws
// std::invalid_argument naming a landmark id it lacks.
AssociationMetrics ComputeAssociationMetrics(const std::vector<LabelledObservation>& observations,
                                             const std::map<int, std::string>& labels);

// Twins (DESIGN.md "Scene files"): feature_<x>_twin is an exact copy of
// feature_<x>. The observations of one twin associated with a landmark
// labelled with the other: what appearance alone cannot tell apart, taken for
// the same object.
int TwinConfusions(const std::vector<LabelledObservation>& observations,
                   const std::map<int, std::string>& landmark_labels);

}  // namespace salsa::harness
