#include "harness/run_figures.h"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include <cmath>

#include "core/geometry/angles.h"
#include "harness/figures/error_figure.h"
#include "harness/figures/map_figure.h"
#include "harness/figures/match_figure.h"
#include "harness/interrupt.h"

namespace salsa::harness {
namespace {

// Thins a per-tick track for drawing (every k-th sample and the last).
std::vector<geometry::Pose2> Thin(const std::vector<geometry::Pose2>& track,
                                  std::size_t every = 5) {
  std::vector<geometry::Pose2> out;
  for (std::size_t i = 0; i < track.size(); i += every) out.push_back(track[i]);
  if (!track.empty() && (track.size() - 1) % every != 0) out.push_back(track.back());
  return out;
}

cv::Mat MapFigure(const Scenario& sc, const std::vector<sim::FeatureObject>& feature_objects,
                  const RunData& data, const RunScores& s, const cv::Mat& grid,
                  const std::string& which) {
  MapFigureInput in;
  const sim::TruthGrid& g = data.truth_grid;
  in.built_grid = grid;
  in.cell_m = in.truth_cell_m = g.cell_m;
  in.origin_x_m = in.truth_origin_x_m = g.origin_x_m;
  in.origin_y_m = in.truth_origin_y_m = g.origin_y_m;
  in.truth_grid = s.truth_map;
  in.truth_path = Thin(data.truth);
  in.estimated_path = Thin(data.estimate);
  in.smoothed_path = Thin(s.smoothed);
  in.dead_reckoning_path = Thin(data.dead_reckoning);
  std::map<std::string, Eigen::Vector2d> objects;
  for (const auto& f : feature_objects) {
    objects[f.body_name] = f.position_world.head<2>();
    in.truth_objects.push_back(f.position_world.head<2>());
  }
  for (const auto& l : s.estimated_landmarks) {
    MapLandmark m{l.id, {l.x_m, l.y_m}, l.covariance, std::nullopt, ""};
    if (auto it = objects.find(l.truth_object); it != objects.end()) {
      m.truth_position_m = it->second;
      m.label = fmt::format("L{} {}", l.id, l.truth_object.substr(l.truth_object.find('_') + 1));
    }
    in.landmarks.push_back(m);
  }
  for (const auto& lc : data.loop_closures)
    in.loop_closures.push_back({lc.truth_pose.x_m, lc.truth_pose.y_m});
  in.title = fmt::format("{} (seed {}): laser grid built along the {} poses, true walls in blue",
                         sc.name, sc.seed, which);
  return DrawMapFigure(in);
}

cv::Mat ErrorFigure(const Scenario& sc, const RunData& data, const RunScores& s) {
  ErrorFigureInput in;
  in.title = fmt::format("{} (seed {}): error against distance travelled", sc.name, sc.seed);
  for (std::size_t i = 0; i < s.slam.series.size(); ++i) {
    in.distance_m.push_back(s.slam.series[i].distance_m);
    in.slam_position_error_m.push_back(s.slam.series[i].position_error_m);
    in.slam_heading_error_deg.push_back(s.slam.series[i].heading_error_deg);
    in.dr_position_error_m.push_back(s.dead_reckoning.series[i].position_error_m);
    in.dr_heading_error_deg.push_back(s.dead_reckoning.series[i].heading_error_deg);
    const Eigen::Matrix3d& P = data.estimate_cov[i];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(P.topLeftCorner<2, 2>());
    in.sigma2_position_m.push_back(2.0 * std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff())));
    in.sigma2_heading_deg.push_back(geometry::RadToDeg(2.0 * std::sqrt(std::max(0.0, P(2, 2)))));
  }
  return DrawErrorFigure(in);
}

}  // namespace

cv::Mat DrawLoopClosureEvidence(const LoopClosureEvidence& ev) {
  const auto matches = MatchDescriptors(ev.first_view.descriptors, ev.closing_view.descriptors);
  const auto& e = ev.event;
  const std::string caption = fmt::format(
      "loop closure: landmark {} ({}), first seen frame {} -> frame {}; {} descriptor matches, d2 "
      "= {:.2f}, "
      "correction {:.3f} m",
      e.landmark_id, ev.truth_object, ev.first_view.frame, ev.camera_frame, e.descriptor_matches,
      e.mahalanobis_sq,
      std::hypot(e.pose_after.x_m - e.pose_before.x_m, e.pose_after.y_m - e.pose_before.y_m));
  return DrawMatchPair(ev.first_view.left_bgr, ev.first_view.keypoints, ev.closing_view.left_bgr,
                       ev.closing_view.keypoints, matches, caption);
}

void WriteRunFigures(const OutputDir& out, const Scenario& sc,
                     const std::vector<sim::FeatureObject>& feature_objects, const RunData& data,
                     const RunScores& s) {
  // Ctrl-C is polled before each figure (each takes a while to draw).
  ThrowIfInterrupted();
  out.WriteImage("map.png",
                 MapFigure(sc, feature_objects, data, s, s.smoothed_map, "smoothed SLAM"));
  ThrowIfInterrupted();
  out.WriteImage("map_online.png",
                 MapFigure(sc, feature_objects, data, s, s.online_map, "online SLAM"));
  ThrowIfInterrupted();
  out.WriteImage("map_dead_reckoning.png",
                 MapFigure(sc, feature_objects, data, s, s.dead_reckoning_map, "dead-reckoning"));
  ThrowIfInterrupted();
  out.WriteImage("errors.png", ErrorFigure(sc, data, s));
}

}  // namespace salsa::harness
