#include "harness/run_outputs.h"

#include <fmt/format.h>

#include "core/geometry/angles.h"
#include "core/slam/consistency.h"
#include "harness/interrupt.h"
#include "harness/io/csv_writer.h"
#include "harness/io/number_format.h"
#include "harness/io/ros_map_writer.h"
#include "harness/io/tum_writer.h"
#include "harness/run_figures.h"

namespace salsa::harness {
namespace {

std::vector<TimedPose> Timed(const RunData& d, const std::vector<geometry::Pose2>& track) {
  std::vector<TimedPose> out;
  out.reserve(track.size());
  for (std::size_t i = 0; i < track.size() && i < d.t_s.size(); ++i)
    out.push_back({d.t_s[i], track[i]});
  return out;
}

void WriteMap(const OutputDir& out, const std::string& stem, const cv::Mat& image,
              const sim::TruthGrid& g) {
  ThrowIfInterrupted();
  out.WriteText(stem + ".pgm", FormatRosPgm(image));
  out.WriteText(stem + ".yaml",
                FormatRosMapYaml(stem + ".pgm", {g.cell_m, g.origin_x_m, g.origin_y_m}));
}

nlohmann::ordered_json PoseJson(const geometry::Pose2& p) {
  return {{"x_m", RoundToSignificant(p.x_m, 9)},
          {"y_m", RoundToSignificant(p.y_m, 9)},
          {"heading_deg", RoundToSignificant(geometry::RadToDeg(p.theta_rad), 9)}};
}

double PositionError(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

void WriteLoopClosures(const OutputDir& out, const RunData& data) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < data.loop_closures.size(); ++i) {
    ThrowIfInterrupted();
    const LoopClosureEvidence& ev = data.loop_closures[i];
    const std::string image = fmt::format("loop_closures/loop_{:03d}.png", i);
    const auto& e = ev.event;
    list.push_back(
        {{"index", i},
         {"frame", ev.camera_frame},
         {"t_s", RoundToSignificant(ev.t_s, 9)},
         {"landmark_id", e.landmark_id},
         {"truth_object", ev.truth_object},
         {"first_seen_frame", ev.first_view.frame},
         {"first_seen_t_s", RoundToSignificant(ev.first_view.t_s, 9)},
         {"travel_since_last_seen_m", RoundToSignificant(e.travel_since_last_seen_m, 6)},
         {"descriptor_matches", e.descriptor_matches},
         {"mahalanobis_sq", RoundToSignificant(e.mahalanobis_sq, 6)},
         {"pose_before", PoseJson(e.pose_before)},
         {"pose_after", PoseJson(e.pose_after)},
         {"truth_pose", PoseJson(ev.truth_pose)},
         {"position_error_before_m",
          RoundToSignificant(PositionError(e.pose_before, ev.truth_pose), 6)},
         {"position_error_after_m",
          RoundToSignificant(PositionError(e.pose_after, ev.truth_pose), 6)},
         {"correction_m", RoundToSignificant(PositionError(e.pose_before, e.pose_after), 6)},
         {"image", image}});
    out.WriteImage(image, DrawLoopClosureEvidence(ev));
  }
  out.WriteJson("loop_closures/loop_closures.json",
                {{"loop_closures", list},
                 {"note",
                  "each image: the landmark's first view (left) and the closing view (right), "
                  "SIFT keypoints that match by the ratio test joined"}});
}

}  // namespace

const std::vector<std::string>& RunOutputNames() {
  static const std::vector<std::string> names = {"report.json",
                                                 "junit.xml",
                                                 "index.html",
                                                 "truth.tum",
                                                 "estimate.tum",
                                                 "smoothed.tum",
                                                 "dead_reckoning.tum",
                                                 "map_online.pgm",
                                                 "map_online.yaml",
                                                 "map_smoothed.pgm",
                                                 "map_smoothed.yaml",
                                                 "map_dead_reckoning.pgm",
                                                 "map_dead_reckoning.yaml",
                                                 "map_truth.pgm",
                                                 "map_truth.yaml",
                                                 "odometry.csv",
                                                 "observations.csv",
                                                 "landmarks.csv",
                                                 "nees_pose.csv",
                                                 "map.png",
                                                 "map_online.png",
                                                 "map_dead_reckoning.png",
                                                 "errors.png",
                                                 "loop_closures/loop_closures.json"};
  return names;
}

void WriteNeesCsv(const OutputDir& out, const RunData& data) {
  std::vector<NeesRow> nees;
  for (std::size_t i = 0; i < data.truth.size(); ++i) {
    nees.push_back(
        {data.t_s[i], slam::PoseNees(data.estimate[i], data.estimate_cov[i], data.truth[i])});
  }
  out.WriteText("nees_pose.csv", FormatNeesCsv(nees));
}

void WriteRunOutputs(const OutputDir& out, const Scenario& sc,
                     const std::vector<sim::FeatureObject>& feature_objects, const RunData& data,
                     const RunScores& s) {
  ThrowIfInterrupted();
  out.WriteText("truth.tum", FormatTumTrajectory(Timed(data, data.truth)));
  out.WriteText("estimate.tum", FormatTumTrajectory(Timed(data, data.estimate)));
  out.WriteText("smoothed.tum", FormatTumTrajectory(Timed(data, s.smoothed)));
  out.WriteText("dead_reckoning.tum", FormatTumTrajectory(Timed(data, data.dead_reckoning)));

  WriteMap(out, "map_online", s.online_map, data.truth_grid);
  WriteMap(out, "map_smoothed", s.smoothed_map, data.truth_grid);
  WriteMap(out, "map_dead_reckoning", s.dead_reckoning_map, data.truth_grid);
  WriteMap(out, "map_truth", s.truth_map, data.truth_grid);

  ThrowIfInterrupted();
  out.WriteText("odometry.csv", FormatOdometryCsv(data.odometry_log));
  out.WriteText("observations.csv", FormatObservationsCsv(data.observation_log));
  std::vector<LandmarkRow> rows;
  for (const auto& l : s.estimated_landmarks) {
    double err = std::nan("");
    for (const auto& pl : s.landmarks.per_landmark) {
      if (pl.id == l.id) err = pl.error_m;
    }
    rows.push_back({l.id, l.x_m, l.y_m, l.covariance(0, 0), l.covariance(0, 1), l.covariance(1, 1),
                    l.truth_object, err});
  }
  out.WriteText("landmarks.csv", FormatLandmarksCsv(rows));
  WriteNeesCsv(out, data);
  WriteLoopClosures(out, data);
  ThrowIfInterrupted();
  WriteRunFigures(out, sc, feature_objects, data, s);
}

}  // namespace salsa::harness
