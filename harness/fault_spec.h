// Faults: what a scenario's `faults:` list injects between the simulator and
// the processing (DESIGN.md "Scenario files", README "Fault scenarios"). Each
// fault is active on the ticks with from_s <= t_s < to_s (a one-tick fault
// fires at the first tick with t_s >= at_s). The simulator itself is never
// wrong: a fault changes what the sensors hand on, or the world they see.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

enum class FaultType {
  kCameraDropout,  // no stereo frames
  kFrozenFrames,   // the last frame before from_s handed on again and again
  kLaserDropout,   // no laser scans
  kLaserSpurious,  // a share of the beams return a short range off nothing
  kImageNoise,     // Gaussian pixel noise on both images (sigma grey levels)
  kImageBlur,      // Gaussian blur of both images (sigma_px)
  kLightDim,       // every light of the scene (headlight included) scaled by factor
  kObjectMoved,    // a feature_ body moved by (dx_m, dy_m) at at_s, for the rest of the run
  kKidnap,         // at at_s the robot is carried, in no time and with no odometry,
                   // to where its path takes it carried_s later
  kOdometrySpike,  // one tick's odometry reading gets dtrans_m and drot_deg added
  kWheelSlip,      // the reported translation is factor x the encoders' reading
};

// "camera_dropout", "frozen_frames", ... (the YAML spelling).
std::string_view FaultTypeName(FaultType type);
// Every type's YAML name, in enum order.
const std::vector<FaultType>& AllFaultTypes();

struct Fault {
  FaultType type = FaultType::kCameraDropout;
  double from_s = 0.0;  // interval faults: from_s <= t_s < to_s; one-tick faults: at_s
  double to_s = std::numeric_limits<double>::infinity();  // to the end when absent
  double sigma = 0.0;     // image_noise: grey levels (0, 128]; image_blur: pixels (0, 20]
  double fraction = 0.0;  // laser_spurious: share of beams (0, 1]
  double factor = 1.0;    // light_dim: [0, 2]; wheel_slip: [0, 10]
  double dx_m = 0.0;      // object_moved: shift in world x, y ([-5, 5] m each)
  double dy_m = 0.0;
  std::string body;        // object_moved: the feature_ body
  double carried_s = 0.0;  // kidnap: (0, 600] s of path skipped
  double dtrans_m = 0.0;   // odometry_spike: [0, 5] m added to the translation
  double drot_deg = 0.0;   // odometry_spike: [-180, 180] degrees added to the first rotation

  // True for faults that act on one tick (at_s): object_moved, kidnap, odometry_spike.
  bool OneTick() const;
  // True on the ticks the fault acts on.
  bool ActiveAt(double t_s) const { return t_s >= from_s && t_s < to_s; }
  // One-tick faults: the index of the first tick with index / tick_hz >= at_s.
  long long FiringTick(double tick_hz) const;
  // "faults[2] (kidnap at 12 s)", for messages.
  std::string Describe(std::size_t index) const;
};

// The first fault (in list order) of `type`, or nullptr.
const Fault* FirstFault(const std::vector<Fault>& faults, FaultType type);

}  // namespace salsa::harness
