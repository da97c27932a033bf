#include "core/stereo/stereo_result.h"

#include <algorithm>

namespace salsa::stereo {

std::string_view ToString(StereoStatus status) {
  switch (status) {
    case StereoStatus::kOk:
      return "ok";
    case StereoStatus::kTooFewMatches:
      return "too_few_matches";
    case StereoStatus::kBehindCamera:
      return "behind_camera";
    case StereoStatus::kTooFar:
      return "too_far";
    case StereoStatus::kTooClose:
      return "too_close";
    case StereoStatus::kAtImageBorder:
      return "at_image_border";
    case StereoStatus::kNotUpright:
      return "not_upright";
    case StereoStatus::kNotPlanar:
      return "not_planar";
  }
  return "unknown";
}

int StereoResult::Count(StereoStatus status) const {
  return static_cast<int>(
      std::count_if(features.begin(), features.end(),
                    [&](const FeatureMeasurement& f) { return f.status == status; }));
}

std::vector<Observation> StereoResult::Observations() const {
  std::vector<Observation> out;
  for (const FeatureMeasurement& f : features)
    if (f.observation) out.push_back(*f.observation);
  return out;
}

}  // namespace salsa::stereo
