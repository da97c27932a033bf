// Time per laser scan (361 beams, mj_ray each, noise drawn) and per truth grid
// on the shipped three-room scene.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/world.h"

namespace {

const std::filesystem::path kScene =
    std::filesystem::path(SALSA_SOURCE_DIR) / "scenes/three_rooms/scene.xml";

void BM_CastLaser(benchmark::State& state) {
  if (!std::filesystem::exists(kScene)) {
    state.SkipWithError("scenes/three_rooms/scene.xml missing");
    return;
  }
  salsa::sim::WorldOptions options;
  options.camera.width_px = 64;  // the camera is not used here
  options.camera.height_px = 48;
  options.laser.beams = static_cast<int>(state.range(0));
  salsa::sim::World world = salsa::sim::World::Load(kScene, options);
  world.SetRobotPose({3.5, 3.0, 0.3});
  salsa::sim::GaussianStream noise(salsa::sim::DeriveSeed(1, "laser.range"));
  for (auto _ : state) {
    salsa::sim::LaserScan scan = world.CastLaser(noise);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
}
BENCHMARK(BM_CastLaser)->Arg(361)->Arg(1081)->Unit(benchmark::kMicrosecond);

void BM_RasterizeTruthGrid(benchmark::State& state) {
  if (!std::filesystem::exists(kScene)) {
    state.SkipWithError("scenes/three_rooms/scene.xml missing");
    return;
  }
  salsa::sim::WorldOptions options;
  options.camera.width_px = 64;
  options.camera.height_px = 48;
  salsa::sim::World world = salsa::sim::World::Load(kScene, options);
  for (auto _ : state) {
    salsa::sim::TruthGrid grid = world.RasterizeTruthGrid(0.1);
    benchmark::DoNotOptimize(grid.occupied.data());
  }
}
BENCHMARK(BM_RasterizeTruthGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
