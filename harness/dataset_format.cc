#include "harness/dataset_format.h"

#include <fmt/format.h>

#include "harness/io/number_format.h"

namespace salsa::harness {
namespace {

std::string N(double v) {
  return FormatNumberExact(v);
}

}  // namespace

std::string TicksRow(const Tick& t) {
  const auto& p = t.truth_pose;
  const auto& e = t.truth_increment;
  const auto& u = t.odometry;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", t.index, N(t.t_s),
                     N(t.distance_m), N(p.x_m), N(p.y_m), N(p.theta_rad), N(e.drot1_rad),
                     N(e.dtrans_m), N(e.drot2_rad), N(u.drot1_rad), N(u.dtrans_m), N(u.drot2_rad),
                     t.camera ? 1 : 0, t.laser ? 1 : 0, t.camera_frame, t.kidnapped ? 1 : 0);
}

std::string VisibleRows(int frame, const std::vector<sim::VisibleObject>& visible) {
  std::string out;
  for (const auto& v : visible) {
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", frame, v.feature_index, v.pixel_area,
                       v.bbox_px.x, v.bbox_px.y, v.bbox_px.width, v.bbox_px.height,
                       N(v.in_image_fraction), N(v.depth_m));
  }
  return out;
}

nlohmann::ordered_json FaultCountsJson(const FaultCounts& c) {
  return {{"frames_dropped", c.frames_dropped}, {"frames_frozen", c.frames_frozen},
          {"scans_dropped", c.scans_dropped},   {"spurious_returns", c.spurious_returns},
          {"noisy_frames", c.noisy_frames},     {"blurred_frames", c.blurred_frames},
          {"dimmed_frames", c.dimmed_frames},   {"objects_moved", c.objects_moved},
          {"kidnaps", c.motion.kidnaps},        {"odometry_spikes", c.motion.odometry_spikes},
          {"slip_ticks", c.motion.slip_ticks}};
}

nlohmann::ordered_json MovesJson(const std::vector<ObjectMove>& moves) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& m : moves)
    out.push_back(
        {{"body_name", m.body_name}, {"t_s", m.t_s}, {"first_camera_frame", m.first_camera_frame}});
  return out;
}

}  // namespace salsa::harness
