// Sweep bookkeeping speed: planning 100 000 trials and merging 1 000 trial
// reports (goals: under 1 s each on the 2-core reference machine).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "harness/metrics/metric_names.h"
#include "harness/sweep_merge.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_spec.h"

namespace fs = std::filesystem;
using namespace salsa::harness;

namespace {

fs::path TempFolder(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("salsa_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void Write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}

void BM_PlanTrials(benchmark::State& state) {
  const fs::path dir = TempFolder("plan");
  Write(dir / "a.yaml", "scene: x.xml\n");
  const int n = static_cast<int>(state.range(0));
  const SweepSpec spec = ParseSweepSpec("scenarios: [a.yaml]\nseeds: 1-" + std::to_string(n) + "\n",
                                        dir / "spec.yaml");
  for (auto _ : state) {
    const SweepPlan plan = MakePlan(spec);
    const std::string json = FormatPlanJson(plan);
    benchmark::DoNotOptimize(json.size());
  }
  state.SetItemsProcessed(state.iterations() * n);
  fs::remove_all(dir);
}
BENCHMARK(BM_PlanTrials)->Arg(100000)->Unit(benchmark::kMillisecond);

// A report.json shaped like `salsa run`'s, with every metric.
std::string FakeReport(std::mt19937_64& rng) {
  std::string metrics;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& m : KnownMetricNames()) {
    metrics +=
        (metrics.empty() ? "" : ",") + std::string("\"") + m + "\":" + std::to_string(u(rng));
  }
  return "{\"scenario\":\"loop\",\"seed\":1,\"passed\":true,\"failures\":[],\"metrics\":{" +
         metrics +
         "},\"timing\":{\"wall_s\":30,\"simulated_s\":99,\"real_time_factor\":3.3,\"stage_ms\":{}}}"
         "\n";
}

void BM_MergeReports(benchmark::State& state) {
  const fs::path dir = TempFolder("merge");
  Write(dir / "a.yaml", "scene: x.xml\n");
  const int n = static_cast<int>(state.range(0));
  const SweepPlan plan = MakePlan(
      ParseSweepSpec("scenarios: [a.yaml]\nseeds: 1-" + std::to_string(n) +
                         "\n"
                         "gates: {pass_rate: {min: 0.9}, ate_rmse_m: {median: {max: 0.1}}}\n",
                     dir / "spec.yaml"));
  WritePlan(dir, plan);
  std::mt19937_64 rng(1);
  std::string nees = "t_s,nees_pose\n0,inf\n";
  for (int k = 1; k < 1000; ++k) nees += std::to_string(k * 0.1) + ",2.5\n";
  for (const auto& t : plan.trials) {
    const fs::path d = dir / "trials" / t.id;
    Write(d / "report.json", FakeReport(rng));
    Write(d / "nees_pose.csv", nees);
    Write(d / "trial.json", "{\"id\":\"" + t.id + "\",\"exit_code\":0}\n");
  }
  for (auto _ : state) {
    const MergeResult r = MergeSweep(dir, /*print=*/false);
    benchmark::DoNotOptimize(r.exit_code);
  }
  state.SetItemsProcessed(state.iterations() * n);
  fs::remove_all(dir);
}
BENCHMARK(BM_MergeReports)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
