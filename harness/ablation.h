// `salsa ablate`: the fixed ablation ladder of one scenario, run as a sweep of
// named variants (sweep_spec.h), and its table. The rungs:
//   filter:   real (the defaults) | known_association | perfect_odometry | both_oracles
//   detector: paper_detector (DetectorOptions::Paper()) | all_candidates (no
//             saliency selection) | uniformity_only | entropy_only |
//             spectral_residual | fine_grained (OpenCV's maps in place of U ⊙ E)
// `real` is the detector's defaults too: one run stands for both ladders' base.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "harness/overrides.h"
#include "harness/sweep_results.h"
#include "harness/sweep_spec.h"
#include "harness/sweep_summary.h"

namespace salsa::harness {

// The rungs, in table order.
const std::vector<NamedVariant>& AblationLadder();

// The metrics of the table, in column order: final_position_error_m,
// ate_rmse_m, landmark_rmse_m, false_landmarks, detection_precision,
// detection_recall.
const std::vector<std::string>& AblationMetrics();

// The sweep spec of an ablation (YAML): the scenario (absolute), the seeds as
// given ("1-5"), `set` from the user's overrides, the ladder as variants.
std::string AblationSpecYaml(const std::filesystem::path& scenario, const std::string& seeds,
                             const std::vector<Override>& overrides);

// The table: a row per rung, each metric's median over the rung's trials with
// its bootstrap 95 % interval ("0.017 [0.007, 0.029]"), and the trials counted.
std::string FormatAblationMarkdown(const std::string& scenario,
                                   const std::vector<VariantSummary>& variants);
nlohmann::ordered_json AblationJson(const std::string& scenario, const SweepPlan& plan,
                                    const std::vector<VariantSummary>& variants);

// One box plot per table metric (over the rung's trials), tiled three to a
// row; an empty Mat when no metric has a finite value.
cv::Mat DrawAblationFigure(const SweepPlan& plan, const std::vector<TrialResult>& results);

}  // namespace salsa::harness
