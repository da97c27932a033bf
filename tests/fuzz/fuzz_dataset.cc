// libFuzzer target: the dataset reader of `salsa replay` (harness/dataset_reader.h).
// The tiny valid dataset of tests/harness/tiny_dataset.h is written once to a
// temporary folder; each input's first byte picks one of its files and the
// rest replaces that file's bytes, then the whole dataset is read as `salsa
// replay` reads it (index, scenario, every CSV, the truth grid, each frame's
// PNGs). Bad input must end in InputError, never a crash, an assert or an
// allocation beyond the reader's limits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "harness/dataset_reader.h"
#include "harness/errors.h"
#include "tests/harness/tiny_dataset.h"

namespace {

namespace h = salsa::harness;
namespace t = salsa::harness::testing;

struct Dataset {
  std::filesystem::path dir;
  std::vector<t::File> files = t::TinyDatasetFiles();
  Dataset() {
    char tmpl[] = "/tmp/salsa-fuzz-dataset-XXXXXX";
    dir = mkdtemp(tmpl);
    t::WriteTinyDataset(dir, files);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Dataset d;
  if (size == 0) return 0;
  const t::File& f = d.files[data[0] % d.files.size()];
  t::WriteBytes(d.dir / f.name, std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const h::DatasetIndex index = h::ReadDatasetIndex(d.dir);
    const h::Scenario sc = h::LoadDatasetScenario(index, {});
    const h::DatasetStreams streams = h::ReadDatasetStreams(index, sc);
    for (const auto& [tick, frame] : streams.frame_at_tick)
      (void)h::ReadDatasetFrame(index, streams, frame, streams.ticks[tick]);
  } catch (const h::InputError&) {
  }
  t::WriteBytes(d.dir / f.name, f.bytes);  // the next input starts from the valid dataset
  return 0;
}
