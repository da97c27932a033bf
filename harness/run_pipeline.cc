#include "harness/run_pipeline.h"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "harness/errors.h"
#include "harness/fault_injector.h"
#include "harness/frontend_cache.h"
#include "harness/interrupt.h"
#include "harness/provenance.h"
#include "harness/sensor_loop.h"
#include "harness/stereo_rig_for.h"
#include "harness/tick_processor.h"

namespace salsa::harness {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The simulator's part of one tick: the robot placed at its true pose, the
// stereo pair rendered and the laser cast on the ticks that have them, through
// the scenario's faults.
// The laser at a tick: cast in the world, or on a cache hit the entry's exact
// scan with this run's range noise drawn on it (the same draws CastLaser makes).
sim::LaserScan CastOrCached(const sim::World& world, SensorLoop& loop, const Tick& t,
                            FrontEndCache* cache) {
  if (cache && cache->hit()) {
    const CachedScan* c = cache->Scan(t.index);
    if (!c) throw std::logic_error(fmt::format("front-end cache: no scan at tick {}", t.index));
    const sim::LaserOptions& o = world.options().laser;
    sim::LaserScan s;
    s.angle_min_rad = o.AngleMinRad();
    s.angle_increment_rad = o.AngleIncrementRad();
    s.max_range_m = o.max_range_m;
    s.height_m = o.height_m;
    s.robot_pose = t.truth_pose;
    s.truth_ranges_m = s.ranges_m = c->truth_ranges_m;
    s.hit_geom_ids.assign(c->hit_geoms.begin(), c->hit_geoms.end());
    sim::AddRangeNoise(&s, o.range_noise_m, loop.laser_noise());
    return s;
  }
  sim::LaserScan s = world.CastLaser(loop.laser_noise());
  if (cache) cache->AddScan(t.index, s.truth_ranges_m, s.hit_geom_ids);
  return s;
}

TickEvent Simulate(sim::World& world, SensorLoop& loop, FaultInjector& faults, const Tick& t,
                   FrontEndCache* cache, StageTimes& times) {
  const bool cache_hit = cache && cache->hit();
  TickEvent ev{t, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  world.SetRobotPose(t.truth_pose);
  const std::size_t moves = faults.moves().size();
  faults.BeforeSensing(world, t);
  if (faults.moves().size() != moves) ev.features_moved = world.features();
  const auto t0 = Clock::now();
  // A cache hit renders nothing (the cache serves only scenarios whose faults
  // leave the images alone: FrontEndCacheUnsupported).
  if (t.camera && !cache_hit) ev.frame = faults.Camera(t, [&] { return world.RenderStereo(); });
  if (t.laser) ev.scan = faults.Laser(t, CastOrCached(world, loop, t, cache));
  times.render_ms += MsSince(t0);
  return ev;
}

// The cache's side of the end of a run: a hit copies the panels the entry
// keeps into the run's folder; a miss commits the entry it built.
void FinishCache(const PipelineOptions& opt, const sim::RendererInfo& renderer) {
  FrontEndCache* cache = opt.frontend_cache;
  if (!cache) return;
  if (!cache->hit()) return cache->Commit(opt.panel_dir, RendererJson(renderer).dump(2));
  namespace fs = std::filesystem;
  std::error_code ec;
  if (opt.panel_dir.empty() || !fs::is_directory(cache->panels_path(), ec)) return;
  for (const auto& e : fs::recursive_directory_iterator(cache->panels_path())) {
    const fs::path to = opt.panel_dir / fs::relative(e.path(), cache->panels_path());
    if (e.is_directory()) continue;
    if (opt.before_panel_file) opt.before_panel_file(to);
    fs::create_directories(to.parent_path(), ec);
    fs::copy_file(e.path(), to, fs::copy_options::overwrite_existing, ec);
    if (ec) throw EnvironmentError(to.string() + ": cannot copy the cached panel: " + ec.message());
  }
}

}  // namespace

RunData RunPipeline(const Scenario& sc, sim::World& world, slam::EkfSlam& ekf,
                    const PipelineOptions& opt) {
  const auto start = Clock::now();
  if (opt.threads != 1 && opt.threads != 2)
    throw std::invalid_argument("RunPipeline: threads must be 1 or 2");
  SensorLoop loop(sc);
  RunData data =
      StartRunData(sc, world.RasterizeTruthGrid(sc.grid.cell_m), loop.total_camera_frames(), opt);
  TickProcessor processor(sc, world.features(), RigFor(world), ekf, data, opt,
                          loop.total_camera_frames());
  FaultInjector faults(sc);
  // The simulation (which owns the GL context) stays on this thread and runs
  // ahead by up to a few ticks.
  DriveTicks(
      processor, opt.threads,
      static_cast<std::size_t>(3 * *sim::TicksPerSample(sc.drive.tick_hz, sc.camera.rate_hz)),
      [&]() -> std::optional<TickEvent> {
        Tick t;
        if (!loop.Next(&t)) return std::nullopt;
        ThrowIfInterrupted();
        return Simulate(world, loop, faults, t, opt.frontend_cache, data.times);
      });
  processor.Finish();
  FinishCache(opt, world.renderer());
  data.faults = faults.counts(loop);
  data.moves = faults.moves();
  data.camera_frames = data.times.frames;
  data.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return data;
}

}  // namespace salsa::harness
