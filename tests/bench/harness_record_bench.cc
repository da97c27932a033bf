// Time per `salsa record` frame on the three-room scene: render the stereo pair
// with its truth, encode and write its four PNG files. Compare with
// sim_render_bench's stereo pair alone to see what the writing costs.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "harness/output_dir.h"
#include "harness/record_frame.h"
#include "sim/world.h"

namespace {

void BM_RecordFrame(benchmark::State& state) {
  auto world = salsa::sim::World::Load(SALSA_SOURCE_DIR "/scenes/three_rooms/scene.xml", {});
  world.SetRobotPose({2.5, 3.6, -1.5707963});
  const auto dir = std::filesystem::temp_directory_path() / "salsa_record_bench";
  const salsa::harness::OutputDir out(dir);
  int i = 0;
  for (auto _ : state) {
    const auto frame = world.RenderStereo();
    salsa::harness::WriteRecordFrame(out, i++ % 4, frame);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecordFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
