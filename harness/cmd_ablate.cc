// `salsa ablate SCENARIO`: the ablation ladder (ablation.h) as a sweep of
// named variants into --out, then its table: ablation.md, ablation.json and
// ablation.png beside the sweep's own files (summary.json, trials.csv, ...).
#include <fmt/format.h>

#include <cstdio>

#include "harness/ablation.h"
#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/output_dir.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_results.h"
#include "harness/sweep_summary.h"

namespace salsa::harness {

namespace fs = std::filesystem;

int RunAblate(const AblateArgs& args) {
  std::error_code ec;
  if (!fs::is_regular_file(args.scenario, ec))
    throw InputError(args.scenario.string() + ": no such scenario file");
  const fs::path scenario = fs::absolute(args.scenario, ec).lexically_normal();
  const fs::path dir = args.out_dir.empty()
                           ? fs::path("runs") / (args.scenario.stem().string() + "-ablation")
                           : args.out_dir;
  // The spec is written first and planned like any sweep: a rerun into the same
  // folder resumes (the same plan), another scenario or seed range is refused.
  const std::string spec_text = AblationSpecYaml(scenario, args.seeds, args.overrides);
  const fs::path spec_file = dir / "ablation.yaml";
  {
    // Validated, and checked against a plan already in the folder, before the
    // spec is written: a refused ablation leaves the folder as it was.
    const SweepSpec spec = ParseSweepSpec(spec_text, spec_file);
    for (const auto& sc : spec.scenarios) ValidateSpecScenario(spec, sc);
    if (fs::is_regular_file(dir / "plan.json", ec)) {
      const SweepPlan old = ReadPlan(dir);
      const SweepPlan planned = MakePlan(spec);
      if (old.plan_hash != planned.plan_hash)
        throw InputError(dir.string() + ": holds another sweep's plan (plan " + old.plan_hash +
                         ", this ablation " + planned.plan_hash + "); use a new --out folder");
    }
  }
  const OutputDir out(dir);
  out.WriteText("ablation.yaml", spec_text);

  SweepRunArgs run;
  run.dir = spec_file;
  run.jobs = args.jobs;
  run.frontend_cache = args.frontend_cache;
  RunSweepAll(run, dir);
  ThrowIfInterrupted();

  const SweepPlan plan = ReadPlan(dir);
  const std::vector<TrialResult> results = ReadTrialResults(dir, plan);
  const std::vector<VariantSummary> variants = SummariseSweep(plan, results);
  const std::string name = args.scenario.stem().string();
  out.WriteText("ablation.md", FormatAblationMarkdown(name, variants));
  out.WriteJson("ablation.json", AblationJson(name, plan, variants));
  const cv::Mat figure = DrawAblationFigure(plan, results);
  if (!figure.empty()) out.WriteImage("ablation.png", figure);

  int incomplete = 0;
  for (const auto& v : variants) incomplete += v.planned - v.completed;
  std::printf("%s", FormatAblationMarkdown(name, variants).c_str());
  std::printf("ablate: %s; wrote %s (ablation.md, ablation.json%s)\n",
              incomplete == 0 ? "every trial completed"
                              : fmt::format("{} trial(s) did not complete", incomplete).c_str(),
              dir.c_str(), figure.empty() ? "" : ", ablation.png");
  return incomplete == 0 ? kExitPassed : kExitThresholdMissed;
}

}  // namespace salsa::harness
