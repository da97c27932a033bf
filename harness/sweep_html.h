// index.html of a sweep folder (`salsa sweep merge` writes it after
// summary.json and the figures): one self-contained page — inline CSS, no
// scripts, nothing from the network; the figures and files are relative links
// into the folder — with
//   the plan: spec, plan hash, trial, variant, scenario and seed counts, gates,
//     links to the folder's data files;
//   an overview row per variant (trials, pass rate with its 95 % interval,
//     gates held, verdict);
//   the sweep's figures (box, grid, pareto: sweep_figures.h);
//   per variant: its overrides, its gates (gate, value, 95 % interval, bound,
//     ok / MISS, detail), pass rate with interval, the failed trials named,
//     the Monte-Carlo ANEES per scenario with its figure, and the statistics of
//     every metric (n, nan, mean, sd, median, p10, p90, min, max, bootstrap 95 %
//     intervals of the mean and of the median);
//   a row per trial (id, variant, scenario, seed, exit code, status, the
//     figure metrics, final_position_error_m, ate_rmse_m, real-time factor),
//     its id linking to trials/<id>/report.json (trial.json for a trial that ran
//     without a report; no link for one that did not run).
// Every text is HTML-escaped.
#pragma once

#include <string>
#include <vector>

#include "harness/output_dir.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_results.h"
#include "harness/sweep_summary.h"

namespace salsa::harness {

// `figures`: paths relative to the sweep folder (WriteSweepFigures' result);
// `files`: other files of the folder to link in the plan section
// ("summary.json", "trials.csv", ...), each assumed to exist.
std::string FormatSweepIndexHtml(const SweepPlan& plan, const std::vector<TrialResult>& results,
                                 const std::vector<VariantSummary>& variants,
                                 const std::vector<std::string>& figures,
                                 const std::vector<std::string>& files = {});

// Writes out/index.html, linking those of plan.json, summary.json, trials.csv,
// timing.csv and junit.xml that exist in the folder. EnvironmentError when it
// cannot write.
void WriteSweepIndexHtml(const OutputDir& out, const SweepPlan& plan,
                         const std::vector<TrialResult>& results,
                         const std::vector<VariantSummary>& variants,
                         const std::vector<std::string>& figures);

}  // namespace salsa::harness
