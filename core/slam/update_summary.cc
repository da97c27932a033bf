#include "core/slam/update_summary.h"

namespace salsa::slam {

std::string_view DecisionName(AssociationDecision d) {
  switch (d) {
    case AssociationDecision::kAssociated:
      return "associated";
    case AssociationDecision::kNewLandmark:
      return "new_landmark";
    case AssociationDecision::kAmbiguous:
      return "ambiguous";
    case AssociationDecision::kNoDescriptorMatch:
      return "no_descriptor_match";
    case AssociationDecision::kLostConflict:
      return "lost_conflict";
    case AssociationDecision::kRangeOutOfBounds:
      return "range_out_of_bounds";
    case AssociationDecision::kTooFewDescriptors:
      return "too_few_descriptors";
    case AssociationDecision::kTooClose:
      return "too_close";
    case AssociationDecision::kInvalidMeasurement:
      return "invalid_measurement";
    case AssociationDecision::kNoOracleKey:
      return "no_oracle_key";
    case AssociationDecision::kOffAnchor:
      return "off_anchor";
  }
  return "unknown";
}

}  // namespace salsa::slam
