// Validation and derived values of the sim options structs.
#include <cmath>
#include <numbers>
#include <sstream>

#include "sim/camera_options.h"
#include "sim/drive_options.h"
#include "sim/laser_options.h"
#include "sim/odometry_options.h"
#include "sim/world.h"

namespace salsa::sim {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string Bad(const std::string& field, const std::string& rule, double value) {
  return field + " must be " + rule + " (got " + Num(value) + ")";
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

CameraIntrinsics StereoCameraOptions::Intrinsics() const {
  const double half_fovy = 0.5 * fovy_deg * std::numbers::pi / 180.0;
  CameraIntrinsics k;
  k.fx = k.fy = 0.5 * height_px / std::tan(half_fovy);
  k.cx = 0.5 * (width_px - 1);
  k.cy = 0.5 * (height_px - 1);
  return k;
}

std::optional<std::string> StereoCameraOptions::Validate() const {
  if (width_px < 1 || width_px > 4096) return Bad("camera.width_px", "in [1, 4096]", width_px);
  if (height_px < 1 || height_px > 4096) return Bad("camera.height_px", "in [1, 4096]", height_px);
  if (!Finite(fovy_deg) || fovy_deg <= 1.0 || fovy_deg >= 179.0)
    return Bad("camera.fovy_deg", "in (1, 179)", fovy_deg);
  if (!Finite(baseline_m) || baseline_m <= 0.0 || baseline_m > 10.0)
    return Bad("camera.baseline_m", "in (0, 10]", baseline_m);
  if (!Finite(height_m) || height_m <= 0.0 || height_m > 10.0) return Bad("camera.height_m", "in (0, 10]", height_m);
  if (!Finite(rate_hz) || rate_hz < 0.01 || rate_hz > 1000.0) return Bad("camera.rate_hz", "in [0.01, 1000]", rate_hz);
  return std::nullopt;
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
  if (beams < 1 || beams > 100000) return Bad("laser.beams", "in [1, 100000]", beams);
  if (!Finite(fov_deg) || fov_deg <= 0.0 || fov_deg > 360.0)
    return Bad("laser.fov_deg", "in (0, 360]", fov_deg);
  if (!Finite(max_range_m) || max_range_m <= 0.0 || max_range_m > 1000.0)
    return Bad("laser.max_range_m", "in (0, 1000]", max_range_m);
  if (!Finite(range_noise_m) || range_noise_m < 0.0 || range_noise_m > 10.0)
    return Bad("laser.range_noise_m", "in [0, 10]", range_noise_m);
  if (!Finite(height_m) || height_m <= 0.0 || height_m > 10.0) return Bad("laser.height_m", "in (0, 10]", height_m);
  if (!Finite(rate_hz) || rate_hz < 0.01 || rate_hz > 1000.0) return Bad("laser.rate_hz", "in [0.01, 1000]", rate_hz);
  return std::nullopt;
}

bool OdometryOptions::IsNoiseFree() const {
  return alpha1 == 0.0 && alpha2 == 0.0 && alpha3 == 0.0 && alpha4 == 0.0 && scale_error == 0.0 &&
         heading_drift_rad_per_m == 0.0;
}

std::optional<std::string> OdometryOptions::Validate() const {
  const double* alphas[] = {&alpha1, &alpha2, &alpha3, &alpha4};
  for (int i = 0; i < 4; ++i) {
    if (!Finite(*alphas[i]) || *alphas[i] < 0.0 || *alphas[i] > 1.0)
      return Bad("odometry.alpha" + std::to_string(i + 1), "in [0, 1]", *alphas[i]);
  }
  if (!Finite(scale_error) || scale_error <= -0.5 || scale_error >= 0.5)
    return Bad("odometry.scale_error", "in (-0.5, 0.5)", scale_error);
  if (!Finite(heading_drift_rad_per_m) || std::abs(heading_drift_rad_per_m) >= 1.0)
    return Bad("odometry.heading_drift_rad_per_m", "in (-1, 1)", heading_drift_rad_per_m);
  return std::nullopt;
}

std::optional<std::string> DriveOptions::Validate() const {
  if (!Finite(speed_mps) || speed_mps < 0.001 || speed_mps > 10.0)
    return Bad("drive.speed_mps", "in [0.001, 10]", speed_mps);
  if (!Finite(turn_rate_dps) || turn_rate_dps < 0.1 || turn_rate_dps > 3600.0)
    return Bad("drive.turn_rate_dps", "in [0.1, 3600]", turn_rate_dps);
  if (!Finite(tick_hz) || tick_hz <= 0.0 || tick_hz > 10000.0)
    return Bad("drive.tick_hz", "in (0, 10000]", tick_hz);
  return std::nullopt;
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
      return std::string(s.field) + " = " + Num(s.rate) + " does not divide drive.tick_hz = " +
             Num(drive.tick_hz) + " into whole ticks";
    }
  }
  return std::nullopt;
}

std::optional<std::string> WorldOptions::Validate() const {
  if (auto e = camera.Validate()) return e;
  return laser.Validate();
}

}  // namespace salsa::sim
