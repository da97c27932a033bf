// Validation and derived values of the sim options structs.
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/options_message.h"
#include "sim/camera_options.h"
#include "sim/drive_options.h"
#include "sim/laser_options.h"
#include "sim/odometry_options.h"
#include "sim/world.h"

namespace salsa::sim {

using core::Closed;
using core::FirstError;
using core::Open;
using core::OpenLow;
using core::OutOfRange;

CameraIntrinsics StereoCameraOptions::Intrinsics() const {
  const double half_fovy = 0.5 * fovy_deg * std::numbers::pi / 180.0;
  CameraIntrinsics k;
  k.fx = k.fy = 0.5 * height_px / std::tan(half_fovy);
  k.cx = 0.5 * (width_px - 1);
  k.cy = 0.5 * (height_px - 1);
  return k;
}

std::optional<std::string> StereoCameraOptions::Validate() const {
  return FirstError({OutOfRange("camera.width_px", width_px, Closed(1, 4096)),
                     OutOfRange("camera.height_px", height_px, Closed(1, 4096)),
                     OutOfRange("camera.fovy_deg", fovy_deg, Open(1, 179)),
                     OutOfRange("camera.baseline_m", baseline_m, OpenLow(0, 10)),
                     OutOfRange("camera.height_m", height_m, OpenLow(0, 10)),
                     OutOfRange("camera.rate_hz", rate_hz, Closed(0.01, 1000))});
}

double LaserOptions::AngleMinRad() const {
  if (fov_deg >= 360.0) return -std::numbers::pi;
  if (beams == 1) return 0.0;
  return -0.5 * fov_deg * std::numbers::pi / 180.0;
}

double LaserOptions::AngleIncrementRad() const {
  const double fov_rad = fov_deg * std::numbers::pi / 180.0;
  if (fov_deg >= 360.0) return fov_rad / beams;
  if (beams == 1) return 0.0;
  return fov_rad / (beams - 1);
}

std::optional<std::string> LaserOptions::Validate() const {
  return FirstError({OutOfRange("laser.beams", beams, Closed(1, 100000)),
                     OutOfRange("laser.fov_deg", fov_deg, OpenLow(0, 360)),
                     OutOfRange("laser.max_range_m", max_range_m, OpenLow(0, 1000)),
                     OutOfRange("laser.range_noise_m", range_noise_m, Closed(0, 10)),
                     OutOfRange("laser.height_m", height_m, OpenLow(0, 10)),
                     OutOfRange("laser.rate_hz", rate_hz, Closed(0.01, 1000))});
}

bool OdometryOptions::IsNoiseFree() const {
  return alpha1 == 0.0 && alpha2 == 0.0 && alpha3 == 0.0 && alpha4 == 0.0 && scale_error == 0.0 &&
         heading_drift_rad_per_m == 0.0;
}

std::optional<std::string> OdometryOptions::Validate() const {
  return FirstError(
      {OutOfRange("odometry.alpha1", alpha1, Closed(0, 1)),
       OutOfRange("odometry.alpha2", alpha2, Closed(0, 1)),
       OutOfRange("odometry.alpha3", alpha3, Closed(0, 1)),
       OutOfRange("odometry.alpha4", alpha4, Closed(0, 1)),
       OutOfRange("odometry.scale_error", scale_error, Open(-0.5, 0.5)),
       OutOfRange("odometry.heading_drift_rad_per_m", heading_drift_rad_per_m, Open(-1, 1))});
}

std::optional<std::string> DriveOptions::Validate() const {
  return FirstError({OutOfRange("drive.speed_mps", speed_mps, Closed(0.001, 10)),
                     OutOfRange("drive.turn_rate_dps", turn_rate_dps, Closed(0.1, 3600)),
                     OutOfRange("drive.tick_hz", tick_hz, OpenLow(0, 10000))});
}

std::optional<long> TicksPerSample(double tick_hz, double rate_hz) {
  if (!(tick_hz > 0.0) || !(rate_hz > 0.0)) return std::nullopt;
  const double ratio = tick_hz / rate_hz;
  if (!(ratio <= 1e6)) return std::nullopt;  // inf for a vanishing rate: no whole number of ticks
  const double whole = std::round(ratio);
  if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) return std::nullopt;
  return static_cast<long>(whole);
}

std::optional<std::string> ValidateSensorRates(const DriveOptions& drive, double camera_rate_hz,
                                               double laser_rate_hz) {
  const struct {
    const char* field;
    double rate;
  } sensors[] = {{"camera.rate_hz", camera_rate_hz}, {"laser.rate_hz", laser_rate_hz}};
  for (const auto& s : sensors) {
    if (!TicksPerSample(drive.tick_hz, s.rate)) {
      std::ostringstream tick;
      tick.precision(10);
      tick << drive.tick_hz;
      return core::WithValue(
          std::string(s.field) + " must divide drive.tick_hz = " + tick.str() + " into whole ticks",
          s.rate);
    }
  }
  return std::nullopt;
}

std::optional<std::string> WorldOptions::Validate() const {
  if (auto e = camera.Validate()) return e;
  return laser.Validate();
}

}  // namespace salsa::sim
