#include "harness/fault_injector.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "harness/errors.h"
#include "sim/random.h"

namespace salsa::harness {
namespace {

void AddNoise(cv::Mat& bgr, double sigma, cv::RNG& rng) {
  cv::Mat noise(bgr.size(), CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat f;
  bgr.convertTo(f, CV_32FC3);
  f += noise;
  f.convertTo(bgr, CV_8UC3);  // rounds and saturates to [0, 255]
}

}  // namespace

void ValidateFaultsInWorld(const Scenario& sc, const sim::World& world, double duration_s) {
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    const Fault& f = sc.faults[i];
    if (f.from_s > duration_s) {
      throw InputError(
          fmt::format("{}: {}: starts at {:g} s, but the run ends at {:g} s: the "
                      "fault would never act",
                      sc.file.string(), f.Describe(i), f.from_s, duration_s));
    }
    if (f.type != FaultType::kObjectMoved) continue;
    std::string known;
    for (const auto& obj : world.features()) {
      if (obj.body_name == f.body) {
        known.clear();
        break;
      }
      known += (known.empty() ? "" : ", ") + obj.body_name;
    }
    if (!known.empty() || world.features().empty()) {
      throw InputError(
          fmt::format("{}: {}: body: the scene has no body '{}' (its feature_ bodies: "
                      "{})",
                      sc.file.string(), f.Describe(i), f.body, known.empty() ? "none" : known));
    }
  }
}

FaultInjector::FaultInjector(const Scenario& scenario)
    : sc_(scenario),
      noise_rng_(SeedsFor(scenario.seed).fault_image_noise),
      spurious_rng_(SeedsFor(scenario.seed).fault_laser_spurious) {}

void FaultInjector::BeforeSensing(sim::World& world, const Tick& t) {
  double scale = 1.0;
  for (const auto& f : sc_.faults) {
    if (f.type == FaultType::kLightDim && f.ActiveAt(t.t_s)) scale *= f.factor;
    if (f.type == FaultType::kObjectMoved && f.FiringTick(sc_.drive.tick_hz) == t.index) {
      world.MoveFeature(f.body, f.dx_m, f.dy_m);
      ++counts_.objects_moved;
      moves_.push_back({f.body, t.t_s, -1});
    }
  }
  scale = std::min(scale, 2.0);
  if (scale != light_scale_) {
    world.SetLightScale(scale);
    light_scale_ = scale;
  }
}

std::optional<sim::StereoFrame> FaultInjector::Camera(
    const Tick& t, const std::function<sim::StereoFrame()>& render) {
  bool dropped = false, frozen = false;
  double noise_sigma = 0.0, blur_sigma = 0.0;
  for (const auto& f : sc_.faults) {
    if (!f.ActiveAt(t.t_s)) continue;
    if (f.type == FaultType::kCameraDropout) dropped = true;
    if (f.type == FaultType::kFrozenFrames) frozen = true;
    if (f.type == FaultType::kImageNoise) noise_sigma = std::hypot(noise_sigma, f.sigma);
    if (f.type == FaultType::kImageBlur) blur_sigma = std::hypot(blur_sigma, f.sigma);
  }
  if (dropped) {
    ++counts_.frames_dropped;
    return std::nullopt;
  }
  if (frozen && last_frame_) {  // the driver hands on the last buffer again
    ++counts_.frames_frozen;
    return last_frame_;
  }
  sim::StereoFrame frame = render();
  for (auto& m : moves_)
    if (m.first_camera_frame < 0) m.first_camera_frame = t.camera_frame;
  if (light_scale_ != 1.0) ++counts_.dimmed_frames;
  if (blur_sigma > 0) {
    cv::GaussianBlur(frame.left_bgr, frame.left_bgr, cv::Size(0, 0), blur_sigma);
    cv::GaussianBlur(frame.right_bgr, frame.right_bgr, cv::Size(0, 0), blur_sigma);
    ++counts_.blurred_frames;
  }
  if (noise_sigma > 0) {
    AddNoise(frame.left_bgr, noise_sigma, noise_rng_);
    AddNoise(frame.right_bgr, noise_sigma, noise_rng_);
    ++counts_.noisy_frames;
  }
  last_frame_ = frame;  // shares the images: nobody writes a frame once handed on
  return frame;
}

std::optional<sim::LaserScan> FaultInjector::Laser(const Tick& t, sim::LaserScan scan) {
  for (const auto& f : sc_.faults) {
    if (!f.ActiveAt(t.t_s)) continue;
    if (f.type == FaultType::kLaserDropout) {
      ++counts_.scans_dropped;
      return std::nullopt;
    }
  }
  for (const auto& f : sc_.faults) {
    if (f.type != FaultType::kLaserSpurious || !f.ActiveAt(t.t_s)) continue;
    constexpr double kMinRange_m = 0.05;
    for (double& r : scan.ranges_m) {
      // Two draws per beam whatever happens, so the stream stays in step.
      const double u = spurious_rng_.uniform(0.0, 1.0);
      const double v = spurious_rng_.uniform(0.0, 1.0);
      if (u >= f.fraction) continue;
      const double far = std::isnan(r) ? scan.max_range_m : std::max(r, kMinRange_m);
      r = kMinRange_m + v * (far - kMinRange_m);  // a return off nothing, short of the truth
      ++counts_.spurious_returns;
    }
  }
  return scan;
}

FaultCounts FaultInjector::counts(const SensorLoop& loop) const {
  FaultCounts c = counts_;
  c.motion = loop.motion_faults();
  return c;
}

}  // namespace salsa::harness
