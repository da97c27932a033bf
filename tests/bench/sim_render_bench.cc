// Time per stereo pair (left RGB + depth + segmentation, right RGB, read-back,
// decoding) on the shipped three-room scene.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/world.h"

namespace {

const std::filesystem::path kScene =
    std::filesystem::path(SALSA_SOURCE_DIR) / "scenes/three_rooms/scene.xml";

void BM_RenderStereo(benchmark::State& state) {
  if (!std::filesystem::exists(kScene)) {
    state.SkipWithError("scenes/three_rooms/scene.xml missing");
    return;
  }
  salsa::sim::WorldOptions options;
  options.camera.width_px = static_cast<int>(state.range(0));
  options.camera.height_px = static_cast<int>(state.range(1));
  salsa::sim::World world = salsa::sim::World::Load(kScene, options);
  world.SetRobotPose({3.5, 3.0, 3.14159});  // living room, looking west at the sofa
  for (auto _ : state) {
    salsa::sim::StereoFrame frame = world.RenderStereo();
    benchmark::DoNotOptimize(frame.left_bgr.data);
  }
  state.SetLabel(world.renderer().gl_renderer);
}
BENCHMARK(BM_RenderStereo)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMillisecond);

void BM_LoadWorld(benchmark::State& state) {
  if (!std::filesystem::exists(kScene)) {
    state.SkipWithError("scenes/three_rooms/scene.xml missing");
    return;
  }
  for (auto _ : state) {
    salsa::sim::World world = salsa::sim::World::Load(kScene, salsa::sim::WorldOptions{});
    benchmark::DoNotOptimize(world.features().data());
  }
}
BENCHMARK(BM_LoadWorld)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
