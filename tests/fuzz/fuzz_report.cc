// libFuzzer target: the reader of a trial's report.json (what `sweep merge`
// reads back from every trial folder). The input is written as one trial's
// report.json beside a valid trial.json; bad input must end in InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "harness/errors.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_results.h"
#include "harness/sweep_run.h"

namespace {

namespace fs = std::filesystem;

const fs::path& SweepDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("salsa_fuzz_report_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace h = salsa::harness;
  h::SweepPlan plan;
  h::SweepTrial t;
  t.id = "0123456789abcdef";
  plan.trials.push_back(t);
  const fs::path trial = h::TrialDir(SweepDir(), t.id);
  fs::create_directories(trial);
  std::ofstream(trial / "trial.json") << R"({"id": "0123456789abcdef", "exit_code": 0})";
  std::ofstream(trial / "report.json", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    (void)h::ReadTrialResults(SweepDir(), plan);
  } catch (const h::InputError&) {
  }
  return 0;
}
