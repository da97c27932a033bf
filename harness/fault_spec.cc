#include "harness/fault_spec.h"

#include <fmt/format.h>

#include <cmath>

namespace salsa::harness {

const std::vector<FaultType>& AllFaultTypes() {
  static const std::vector<FaultType> kAll = {
      FaultType::kCameraDropout, FaultType::kFrozenFrames, FaultType::kLaserDropout,
      FaultType::kLaserSpurious, FaultType::kImageNoise,   FaultType::kImageBlur,
      FaultType::kLightDim,      FaultType::kObjectMoved,  FaultType::kKidnap,
      FaultType::kOdometrySpike, FaultType::kWheelSlip};
  return kAll;
}

std::string_view FaultTypeName(FaultType type) {
  switch (type) {
    case FaultType::kCameraDropout:
      return "camera_dropout";
    case FaultType::kFrozenFrames:
      return "frozen_frames";
    case FaultType::kLaserDropout:
      return "laser_dropout";
    case FaultType::kLaserSpurious:
      return "laser_spurious";
    case FaultType::kImageNoise:
      return "image_noise";
    case FaultType::kImageBlur:
      return "image_blur";
    case FaultType::kLightDim:
      return "light_dim";
    case FaultType::kObjectMoved:
      return "object_moved";
    case FaultType::kKidnap:
      return "kidnap";
    case FaultType::kOdometrySpike:
      return "odometry_spike";
    case FaultType::kWheelSlip:
      return "wheel_slip";
  }
  return "unknown";
}

bool Fault::OneTick() const {
  return type == FaultType::kObjectMoved || type == FaultType::kKidnap ||
         type == FaultType::kOdometrySpike;
}

long long Fault::FiringTick(double tick_hz) const {
  long long k = static_cast<long long>(std::ceil(from_s * tick_hz));
  while (k > 0 && (k - 1) / tick_hz >= from_s) --k;
  while (k / tick_hz < from_s) ++k;
  return k;
}

std::string Fault::Describe(std::size_t index) const {
  if (OneTick())
    return fmt::format("faults[{}] ({} at {:g} s)", index, FaultTypeName(type), from_s);
  if (std::isinf(to_s))
    return fmt::format("faults[{}] ({} from {:g} s)", index, FaultTypeName(type), from_s);
  return fmt::format("faults[{}] ({} from {:g} s to {:g} s)", index, FaultTypeName(type), from_s,
                     to_s);
}

const Fault* FirstFault(const std::vector<Fault>& faults, FaultType type) {
  for (const auto& f : faults)
    if (f.type == type) return &f;
  return nullptr;
}

}  // namespace salsa::harness
