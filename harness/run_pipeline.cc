#include "harness/run_pipeline.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <future>

#include "core/geometry/odometry_increment.h"
#include "core/saliency/feature_detector.h"
#include "core/stereo/right_features.h"
#include "core/stereo/stereo_measurer.h"
#include "harness/detection_scoring.h"
#include "harness/interrupt.h"
#include "harness/io/detect_outputs.h"
#include "harness/pose_convert.h"
#include "harness/progress.h"
#include "harness/sensor_loop.h"

namespace salsa::harness {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

stereo::StereoRig RigFor(const Scenario& sc, const sim::World& world) {
  const sim::CameraIntrinsics K = world.intrinsics();
  stereo::StereoRig rig;
  rig.fx = K.fx;
  rig.fy = K.fy;
  rig.cx = K.cx;
  rig.cy = K.cy;
  rig.baseline_m = sc.camera.baseline_m;
  // The simulator mounts the left camera at robot (0, +baseline/2, height).
  rig.T_robot_left_camera =
      stereo::ForwardLookingCamera({0.0, sc.camera.baseline_m / 2.0, sc.camera.height_m});
  return rig;
}

mapping::GridBounds BoundsOf(const sim::TruthGrid& g) {
  return {g.origin_x_m, g.origin_y_m, g.origin_x_m + g.width * g.cell_m, g.origin_y_m + g.height * g.cell_m};
}

// The frames whose detection stages are written: evenly spread, never the first.
std::vector<int> PanelFrames(int total_frames, int panels) {
  std::vector<int> out;
  for (int i = 1; i <= panels && total_frames > 0; ++i) {
    const int f = static_cast<int>(static_cast<long long>(total_frames) * i / (panels + 1));
    if (out.empty() || out.back() != f) out.push_back(f);
  }
  return out;
}

}  // namespace

RunData RunPipeline(const Scenario& sc, sim::World& world, slam::EkfSlam& ekf, const PipelineOptions& opt) {
  const auto start = Clock::now();
  RunData data;
  SensorLoop loop(sc);
  const saliency::FeatureDetector detector(sc.detector);
  const stereo::StereoMeasurer measurer(RigFor(sc, world), sc.stereo);
  const auto& features = world.features();

  data.truth_grid = world.RasterizeTruthGrid(sc.grid.cell_m);
  data.grid_options = sc.grid;
  data.grid_options.margin_m = 0.0;  // the truth grid's own extent: one geometry for every map
  data.online_grid.emplace(data.grid_options, BoundsOf(data.truth_grid));
  data.dead_reckoning_grid.emplace(data.grid_options, BoundsOf(data.truth_grid));
  data.scan_angle_min_rad = sc.laser.AngleMinRad();
  data.scan_angle_increment_rad = sc.laser.AngleIncrementRad();
  data.scan_max_range_m = sc.laser.max_range_m;
  data.panel_frames = opt.panel_dir.empty() ? std::vector<int>{}
                                            : PanelFrames(loop.total_camera_frames(), opt.detection_panels);

  Progress progress("run: frame", loop.total_camera_frames());
  geometry::Pose2 dead_reckoning = ToCore(sc.robot.start);
  Tick t;
  while (loop.Next(&t)) {
    ThrowIfInterrupted();
    world.SetRobotPose(t.truth_pose);
    const geometry::Pose2 truth = ToCore(t.truth_pose);
    if (t.index > 0) {
      const sim::OdometryReading& reading = sc.oracle.perfect_odometry ? t.truth_increment : t.odometry;
      const geometry::OdometryIncrement u = ToCore(reading);
      const auto t0 = Clock::now();
      ekf.Predict(u);
      data.times.ekf_ms += MsSince(t0);
      ++data.times.predicts;
      dead_reckoning = geometry::ApplyIncrement(dead_reckoning, u);
      data.odometry_log.push_back({t.t_s, u.drot1_rad, u.dtrans_m, u.drot2_rad});
    }

    if (t.camera) {
      auto t0 = Clock::now();
      const sim::StereoFrame frame = world.RenderStereo();
      data.times.render_ms += MsSince(t0);

      // Left: the whole detector; right: SIFT only, on the other core.
      t0 = Clock::now();
      cv::Mat right_grey;
      cv::cvtColor(frame.right_bgr, right_grey, cv::COLOR_BGR2GRAY);
      auto right_future = std::async(std::launch::async, [&] {
        return stereo::ComputeRightFeatures(right_grey, sc.stereo.sift);
      });
      const bool panel = std::find(data.panel_frames.begin(), data.panel_frames.end(), t.camera_frame) !=
                         data.panel_frames.end();
      saliency::DetectionDebug debug;
      const saliency::DetectionResult detection = detector.Detect(frame.left_bgr, panel ? &debug : nullptr);
      const stereo::RightFeatures right = right_future.get();
      data.times.detect_ms += MsSince(t0);
      if (panel) {
        WriteDetectOutputs(frame.left_bgr, detection, debug,
                           opt.panel_dir / fmt::format("frame_{:05d}", t.camera_frame));
      }
      ScoreDetection(data.detection, detection, frame);

      t0 = Clock::now();
      std::vector<stereo::FeatureKeypoints> inputs;
      for (std::size_t i = 0; i < detection.features.size(); ++i) {
        const auto& f = detection.features[i];
        inputs.push_back({static_cast<int>(i), f.keypoints, f.descriptors});
      }
      const stereo::StereoResult measured = measurer.Measure(inputs, right);
      const std::vector<stereo::Observation> observations = measured.Observations();
      data.times.stereo_ms += MsSince(t0);

      // Ground truth behind each observation (the harness's eyes only).
      std::vector<std::string> truth_objects;
      for (const auto& o : observations) {
        const int obj = TruthObjectOf(detection.features[o.feature_index], frame.object_ids);
        truth_objects.push_back(obj >= 0 ? features[obj].body_name : std::string(kNoObject));
      }

      t0 = Clock::now();
      const slam::UpdateSummary summary =
          sc.oracle.known_association
              ? ekf.UpdateWithKnownAssociation(observations, [&] {
                  std::vector<std::string> keys;
                  for (const auto& k : truth_objects) keys.push_back(k == kNoObject ? "" : k);
                  return keys;
                }())
              : ekf.Update(observations);
      data.times.ekf_ms += MsSince(t0);

      for (std::size_t i = 0; i < observations.size(); ++i) {
        const auto& o = observations[i];
        const auto& outcome = summary.outcomes[i];
        data.observation_log.push_back({t.t_s, t.camera_frame, o.range_m, o.bearing_rad, o.covariance(0, 0),
                                        o.covariance(0, 1), o.covariance(1, 1), outcome.landmark_id,
                                        truth_objects[i]});
        data.labelled.push_back({outcome.landmark_id, truth_objects[i]});
        const auto& f = detection.features[o.feature_index];
        if (outcome.decision == slam::AssociationDecision::kNewLandmark) {
          data.first_views[outcome.landmark_id] = {t.camera_frame, t.t_s, frame.left_bgr, f.keypoints,
                                                   f.descriptors};
        }
        if (truth_objects[i] != kNoObject) {
          const int obj = TruthObjectOf(f, frame.object_ids);
          data.stereo_samples.push_back(
              {truth, features[obj].position_world.head<2>(), o.range_m, o.bearing_rad, o.covariance});
        }
      }
      for (const auto& lc : summary.loop_closures) {
        LoopClosureEvidence ev;
        ev.event = lc;
        ev.t_s = t.t_s;
        ev.camera_frame = t.camera_frame;
        ev.truth_pose = truth;
        ev.truth_object = truth_objects[lc.observation_index];
        if (auto it = data.first_views.find(lc.landmark_id); it != data.first_views.end()) {
          ev.first_view = it->second;
        }
        const auto& f = detection.features[observations[lc.observation_index].feature_index];
        ev.closing_view = {t.camera_frame, t.t_s, frame.left_bgr, f.keypoints, f.descriptors};
        data.loop_closures.push_back(std::move(ev));
      }
      ++data.times.frames;
      progress.Update(t.camera_frame + 1,
                      fmt::format("t {:.1f} s  landmarks {}  loops {}", t.t_s, ekf.landmark_count(),
                                  data.loop_closures.size()));
    }

    if (t.laser) {
      auto t0 = Clock::now();
      sim::LaserScan scan = world.CastLaser(loop.laser_noise());
      data.times.render_ms += MsSince(t0);
      t0 = Clock::now();
      const mapping::ScanView view{scan.ranges_m, scan.angle_min_rad, scan.angle_increment_rad,
                                   scan.max_range_m, {}};
      data.online_grid->Integrate(ekf.pose(), view);
      data.dead_reckoning_grid->Integrate(dead_reckoning, view);
      data.times.grid_ms += MsSince(t0);
      ++data.times.scans;
      data.scans.push_back({std::move(scan.ranges_m), data.truth.size()});
    }

    data.t_s.push_back(t.t_s);
    data.distance_m.push_back(t.distance_m);
    data.truth.push_back(truth);
    data.estimate.push_back(ekf.pose());
    data.estimate_cov.push_back(ekf.pose_covariance());
    data.dead_reckoning.push_back(dead_reckoning);
  }
  progress.Finish();
  data.camera_frames = data.times.frames;
  data.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return data;
}

}  // namespace salsa::harness
