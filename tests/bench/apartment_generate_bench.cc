// `salsa generate`'s cost per apartment (goal: under 1 s on the 2-core
// reference machine, textures included): drawing the apartment (layout,
// furniture, path, visibility, reading and resizing the photographs), then
// the scene text and every texture encoded as PNG, as the command writes them.
// Seeds cycle through the test set 1000-1049; the first pass reads the image
// files from disk, later ones from the page cache.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include <vector>

#include "sim/apartment/apartment.h"

namespace {

using namespace salsa::sim::apartment;

void BM_GenerateApartment(benchmark::State& state) {
  std::uint64_t seed = 1000;
  std::size_t bytes = 0;
  for (auto _ : state) {
    GenerateOptions o;
    o.seed = seed;
    seed = seed == 1049 ? 1000 : seed + 1;
    const Apartment a = Generate(o);
    std::string xml = SceneXml(a);
    bytes += xml.size();
    if (state.range(0)) {
      for (const Texture& t : a.textures) {
        std::vector<uchar> png;
        cv::imencode(".png", t.image, png);
        bytes += png.size();
      }
    }
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes_per_apartment"] =
      benchmark::Counter(static_cast<double>(bytes) / state.iterations());
}
BENCHMARK(BM_GenerateApartment)
    ->ArgName("encode_png")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);

}  // namespace

BENCHMARK_MAIN();
