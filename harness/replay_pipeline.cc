#include "harness/replay_pipeline.h"

#include <chrono>
#include <stdexcept>

#include "harness/interrupt.h"
#include "harness/stereo_rig_for.h"
#include "harness/tick_processor.h"
#include "sim/camera_mount.h"

namespace salsa::harness {

RunData RunRecordedPipeline(const Scenario& sc, const DatasetIndex& index,
                            const DatasetStreams& streams, slam::EkfSlam& ekf,
                            const PipelineOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (opt.frontend_cache) throw std::invalid_argument("RunRecordedPipeline: no front-end cache");
  RunData data = StartRunData(sc, streams.truth_grid, index.frames, opt);
  // The rig the simulator builds from the same camera options (World::camera_mount).
  TickProcessor processor(sc, streams.objects,
                          RigFor(sc.camera.Intrinsics(), sim::StereoMountOf(sc.camera)), ekf, data,
                          opt, index.frames);
  std::vector<sim::FeatureObject> features = streams.objects;
  std::size_t next_tick = 0;
  DriveTicks(
      processor, opt.threads,
      static_cast<std::size_t>(3 * *sim::TicksPerSample(sc.drive.tick_hz, sc.camera.rate_hz)),
      [&]() -> std::optional<TickEvent> {
        if (next_tick == streams.ticks.size()) return std::nullopt;
        ThrowIfInterrupted();
        const Tick& t = streams.ticks[next_tick++];
        TickEvent ev{t, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
        if (const auto it = streams.moved.find(t.index); it != streams.moved.end()) {
          for (const auto& [object, position] : it->second)
            features[object].position_world = position;
          ev.features_moved = features;
        }
        const auto t0 = Clock::now();
        if (const auto it = streams.frame_at_tick.find(t.index); it != streams.frame_at_tick.end())
          ev.frame = ReadDatasetFrame(index, streams, it->second, t);
        if (const auto it = streams.scan_at_tick.find(t.index); it != streams.scan_at_tick.end()) {
          sim::LaserScan s;
          s.ranges_m = it->second;
          s.angle_min_rad = sc.laser.AngleMinRad();
          s.angle_increment_rad = sc.laser.AngleIncrementRad();
          s.max_range_m = sc.laser.max_range_m;
          s.height_m = sc.laser.height_m;
          s.robot_pose = t.truth_pose;
          ev.scan = std::move(s);
        }
        data.times.render_ms +=
            std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        return ev;
      });
  processor.Finish();
  data.faults = index.faults;
  data.moves = index.moves;
  data.camera_frames = data.times.frames;
  data.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return data;
}

}  // namespace salsa::harness
