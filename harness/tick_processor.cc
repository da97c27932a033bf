#include "harness/tick_processor.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/geometry/odometry_increment.h"
#include "harness/bounded_queue.h"
#include "harness/detection_scoring.h"
#include "harness/frontend_cache.h"
#include "harness/io/detect_outputs.h"
#include "harness/pose_convert.h"

namespace salsa::harness {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

mapping::GridBounds BoundsOf(const sim::TruthGrid& g) {
  return {g.origin_x_m, g.origin_y_m, g.origin_x_m + g.width * g.cell_m,
          g.origin_y_m + g.height * g.cell_m};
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

RunData StartRunData(const Scenario& sc, sim::TruthGrid truth_grid, int total_frames,
                     const PipelineOptions& opt) {
  RunData data;
  data.threads = opt.threads;
  for (const auto& f : sc.faults) {
    if (f.type == FaultType::kCameraDropout || f.type == FaultType::kFrozenFrames)
      data.camera_outages.emplace_back(f.from_s, f.to_s);
  }
  data.truth_grid = std::move(truth_grid);
  data.grid_options = sc.grid;
  data.grid_options.margin_m = 0.0;  // the truth grid's own extent: one geometry for every map
                                     // (so grid.margin_m is not a scenario key)
  data.online_grid.emplace(data.grid_options, BoundsOf(data.truth_grid));
  data.dead_reckoning_grid.emplace(data.grid_options, BoundsOf(data.truth_grid));
  data.scan_angle_min_rad = sc.laser.AngleMinRad();
  data.scan_angle_increment_rad = sc.laser.AngleIncrementRad();
  data.scan_max_range_m = sc.laser.max_range_m;
  data.panel_frames =
      opt.panel_dir.empty() ? std::vector<int>{} : PanelFrames(total_frames, opt.detection_panels);
  return data;
}

TickProcessor::TickProcessor(const Scenario& sc, std::vector<sim::FeatureObject> features,
                             const stereo::StereoRig& rig, slam::EkfSlam& ekf, RunData& data,
                             const PipelineOptions& opt, int total_frames)
    : sc_(sc),
      features_(std::move(features)),
      ekf_(ekf),
      data_(data),
      opt_(opt),
      panel_frames_(data.panel_frames),
      detection_options_(data.detection.options()),
      step_(sc.detector, rig, sc.stereo),
      dead_reckoning_(ToCore(sc.robot.start)),
      progress_("run: frame", total_frames) {}

bool TickProcessor::FromCache(const Tick& t) const {
  return t.camera && opt_.frontend_cache && opt_.frontend_cache->hit();
}

void TickProcessor::Arrive(TickEvent& ev) {
  const Tick& t = ev.tick;
  if (!ev.frame || FromCache(t)) return;
  FrameWork& w = ev.work.emplace();
  w.measured.repeated = step_.IsRepeat(ev.frame->left_bgr, ev.frame->right_bgr);
  w.panel = !w.measured.repeated && std::find(panel_frames_.begin(), panel_frames_.end(),
                                              t.camera_frame) != panel_frames_.end();
}

void TickProcessor::Measure(TickEvent& ev) const {
  if (!ev.work || ev.work->measured.repeated) return;
  FrameWork& w = *ev.work;
  const sim::StereoFrame& frame = *ev.frame;
  w.measured = step_.MeasureNew(frame.left_bgr, frame.right_bgr, w.panel ? &w.debug : nullptr);
  // The frame scored on its own (what the cache keeps of it), and the ground
  // truth behind each observation (the harness's eyes only).
  DetectionAccumulator scored(detection_options_);
  ScoreDetection(scored, w.measured.detection, frame);
  w.scored = scored.Result();
  for (const auto& o : w.measured.observations)
    w.truth_index.push_back(
        TruthObjectOf(w.measured.detection.features[o.feature_index], frame.object_ids));
}

void TickProcessor::Process(TickEvent& ev) {
  const Tick& t = ev.tick;
  if (ev.features_moved) features_ = std::move(*ev.features_moved);
  if (t.index > 0) Predict(t);
  if (FromCache(t)) {
    CameraFromCache(t);
  } else if (ev.frame) {
    if (!ev.work) throw std::logic_error("TickProcessor: a frame processed without Arrive");
    Camera(t, *ev.frame, *ev.work);
  }
  if (ev.scan) Laser(*ev.scan);
  data_.t_s.push_back(t.t_s);
  data_.distance_m.push_back(t.distance_m);
  data_.truth.push_back(ToCore(t.truth_pose));
  data_.estimate.push_back(ekf_.pose());
  data_.estimate_cov.push_back(ekf_.pose_covariance());
  data_.dead_reckoning.push_back(dead_reckoning_);
}

void TickProcessor::Predict(const Tick& t) {
  const sim::OdometryReading& reading =
      sc_.oracle.perfect_odometry ? t.truth_increment : t.odometry;
  const geometry::OdometryIncrement u = ToCore(reading);
  const auto t0 = Clock::now();
  ekf_.Predict(u);
  data_.times.ekf_ms += MsSince(t0);
  ++data_.times.predicts;
  dead_reckoning_ = geometry::ApplyIncrement(dead_reckoning_, u);
  data_.odometry_log.push_back({t.t_s, u.drot1_rad, u.dtrans_m, u.drot2_rad});
}

void TickProcessor::Laser(sim::LaserScan& scan) {
  const auto t0 = Clock::now();
  const mapping::ScanView view{
      scan.ranges_m, scan.angle_min_rad, scan.angle_increment_rad, scan.max_range_m, {}};
  data_.online_grid->Integrate(ekf_.pose(), view);
  data_.dead_reckoning_grid->Integrate(dead_reckoning_, view);
  data_.times.grid_ms += MsSince(t0);
  ++data_.times.scans;
  data_.scans.push_back({std::move(scan.ranges_m), data_.truth.size()});
}

void TickProcessor::Camera(const Tick& t, const sim::StereoFrame& frame, FrameWork& w) {
  // The frame step (core/pipeline/frame_step.h) measured in Measure; the truth
  // scoring, panels and logs only read what it found.
  const pipeline::FrameMeasurement& measured = w.measured;
  FrontEndCache* cache = opt_.frontend_cache;
  if (measured.repeated) {  // a frozen camera's pair: no new measurement
    ++data_.repeated_frames_skipped;
    if (cache) cache->Add({t.camera_frame, ForCache(measured), {}, {}}, frame.left_bgr);
    return;
  }
  const saliency::DetectionResult& detection = measured.detection;
  data_.times.detect_ms += detection.timings.total_ms;  // the detector's own clock
  data_.times.stereo_ms += measured.stereo_ms;
  if (w.panel) {
    WriteDetectOutputs(frame.left_bgr, detection, w.debug, step_.detector().options(),
                       opt_.panel_dir / fmt::format("frame_{:05d}", t.camera_frame),
                       opt_.before_panel_file);
  }
  data_.detection.Add(w.scored);
  if (cache)
    cache->Add({t.camera_frame, ForCache(measured), w.truth_index, w.scored}, frame.left_bgr);
  Consume(t, measured, w.truth_index, [&] { return frame.left_bgr; });
}

void TickProcessor::CameraFromCache(const Tick& t) {
  const CachedFrame* cached = opt_.frontend_cache->Frame(t.camera_frame);
  if (!cached)  // Load checked every frame is there
    throw std::logic_error(fmt::format("front-end cache: no frame {}", t.camera_frame));
  if (cached->measured.repeated) {
    ++data_.repeated_frames_skipped;
    return;
  }
  data_.detection.Add(cached->detection);
  cv::Mat left;  // read once, when a view needs it
  Consume(t, cached->measured, cached->truth_index, [&] {
    if (left.empty()) left = opt_.frontend_cache->LeftImage(t.camera_frame);
    return left;
  });
}

void TickProcessor::Consume(const Tick& t, const pipeline::FrameMeasurement& measured,
                            const std::vector<int>& truth_index,
                            const std::function<cv::Mat()>& left) {
  const saliency::DetectionResult& detection = measured.detection;
  const std::vector<stereo::Observation>& observations = measured.observations;
  const geometry::Pose2 truth = ToCore(t.truth_pose);
  std::vector<std::string> truth_objects;
  for (const int obj : truth_index)
    truth_objects.push_back(obj >= 0 ? features_[obj].body_name : std::string(kNoObject));

  const auto t0 = Clock::now();
  std::vector<std::string> keys;  // oracle ablation: the truth handed in, under its name
  if (sc_.oracle.known_association) {
    for (std::size_t i = 0; i < truth_objects.size(); ++i)
      keys.push_back(truth_index[i] >= 0 ? truth_objects[i] : "");
  }
  const slam::UpdateSummary summary =
      pipeline::FrameStep::Update(ekf_, measured, sc_.oracle.known_association ? &keys : nullptr);
  data_.times.ekf_ms += MsSince(t0);

  for (std::size_t i = 0; i < observations.size(); ++i) {
    const auto& o = observations[i];
    const auto& outcome = summary.outcomes[i];
    ObservationRow row{t.t_s,
                       t.camera_frame,
                       o.range_m,
                       o.bearing_rad,
                       o.covariance(0, 0),
                       o.covariance(0, 1),
                       o.covariance(1, 1),
                       outcome.landmark_id,
                       truth_objects[i],
                       std::string(slam::DecisionName(outcome.decision)),
                       outcome.mahalanobis_sq,
                       outcome.descriptor_matches};
    if (outcome.anchored_z) {
      row.anchored_range_m = outcome.anchored_z->x();
      row.anchored_bearing_rad = outcome.anchored_z->y();
    }
    if (truth_index[i] >= 0) {
      const StereoSample sample{truth, features_[truth_index[i]].position_world.head<2>(),
                                o.range_m, o.bearing_rad, o.covariance};
      const Eigen::Vector2d e = StereoError(sample);
      row.range_error_m = e.x();
      row.bearing_error_rad = e.y();
      data_.stereo_samples.push_back(sample);
    }
    data_.observation_log.push_back(std::move(row));
    data_.labelled.push_back({outcome.landmark_id, truth_objects[i]});
    const auto& f = detection.features[o.feature_index];
    if (outcome.decision == slam::AssociationDecision::kNewLandmark) {
      data_.first_views[outcome.landmark_id] = {t.camera_frame, t.t_s, left(), f.keypoints,
                                                f.descriptors};
    }
  }
  for (const auto& lc : summary.loop_closures) {
    LoopClosureEvidence ev;
    ev.event = lc;
    ev.t_s = t.t_s;
    ev.camera_frame = t.camera_frame;
    ev.truth_pose = truth;
    ev.truth_object = truth_objects[lc.observation_index];
    if (auto it = data_.first_views.find(lc.landmark_id); it != data_.first_views.end()) {
      ev.first_view = it->second;
    }
    const auto& f = detection.features[observations[lc.observation_index].feature_index];
    ev.closing_view = {t.camera_frame, t.t_s, left(), f.keypoints, f.descriptors};
    data_.loop_closures.push_back(std::move(ev));
  }
  ++data_.times.frames;
  const double wall_s = std::chrono::duration<double>(Clock::now() - start_).count();
  progress_.Update(t.camera_frame + 1,
                   fmt::format("sim {:.1f} s  rtf {:.2f}  landmarks {}  loops {}", t.t_s,
                               wall_s > 0 ? t.t_s / wall_s : 0.0, ekf_.landmark_count(),
                               data_.loop_closures.size()));
}

void DriveTicks(TickProcessor& processor, int threads, std::size_t queue_ticks,
                const std::function<std::optional<TickEvent>()>& next) {
  if (threads != 1 && threads != 2)
    throw std::invalid_argument("DriveTicks: threads must be 1 or 2");
  if (threads == 1) {
    while (auto ev = next()) {
      processor.Arrive(*ev);
      processor.Measure(*ev);
      processor.Process(*ev);
    }
    return;
  }
  // Each tick, as it arrives, goes into the queue for the processing thread;
  // a tick with a frame is also handed to the two measuring threads at once,
  // so frames k and k+1 are measured together while the processing thread
  // waits for frame k's measurement (its future) and processes in tick order.
  // A Pending stays where it is (unique_ptr) while a measuring thread works on it.
  struct Pending {
    TickEvent ev;
    std::future<void> measured;  // valid when the tick has a frame to measure
  };
  BoundedQueue<std::unique_ptr<Pending>> ticks(queue_ticks);
  BoundedQueue<std::packaged_task<void()>> jobs(queue_ticks);
  std::exception_ptr failure;
  std::thread processing([&] {
    try {
      while (auto p = ticks.Pop()) {
        if ((*p)->measured.valid()) (*p)->measured.get();  // rethrows Measure's exception
        processor.Process((*p)->ev);
      }
    } catch (...) {
      failure = std::current_exception();
      ticks.Close();
    }
  });
  auto measure = [&] {
    while (auto job = jobs.Pop()) (*job)();  // a job's exception goes to its future
  };
  std::thread measuring_a(measure), measuring_b(measure);
  // The processing thread first (it may wait on a job), then the measuring
  // threads (they finish their jobs, whose ticks the queue still holds).
  const auto stop = [&] {
    ticks.Close();
    processing.join();
    jobs.Close();
    measuring_a.join();
    measuring_b.join();
  };
  try {
    while (auto ev = next()) {
      auto p = std::make_unique<Pending>(Pending{std::move(*ev), {}});
      processor.Arrive(p->ev);
      std::packaged_task<void()> job;
      if (p->ev.work && !p->ev.work->measured.repeated) {
        job = std::packaged_task<void()>([&processor, ev = &p->ev] { processor.Measure(*ev); });
        p->measured = job.get_future();
      }
      // The tick first: when the processing has failed it is dropped here with
      // its job never started. `jobs` closes only in stop(), so the job, once
      // queued, runs before its tick (kept by `ticks` or the processing) goes.
      if (!ticks.Push(std::move(p))) break;
      if (job.valid()) jobs.Push(std::move(job));
    }
  } catch (...) {
    stop();
    throw;
  }
  stop();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace salsa::harness
