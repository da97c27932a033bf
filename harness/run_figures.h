// The PNG figures of a run: map.png (the paper's Fig. 17: truth walls, the
// built grid, truth / estimated / smoothed / dead-reckoning paths, landmarks
// with 2σ ellipses and their truth positions, loop-closure markers),
// errors.png (position and heading error against distance for SLAM and dead
// reckoning, with the filter's 2σ bound), and one image pair per loop closure.
#pragma once

#include <opencv2/core.hpp>

#include "harness/output_dir.h"
#include "harness/run_data.h"
#include "harness/run_metrics.h"
#include "harness/scenario.h"
#include "sim/frame.h"

namespace salsa::harness {

void WriteRunFigures(const OutputDir& out, const Scenario& scenario,
                     const std::vector<sim::FeatureObject>& feature_objects, const RunData& data,
                     const RunScores& scores);

// The landmark's first view beside the closing view, matched keypoints joined.
cv::Mat DrawLoopClosureEvidence(const LoopClosureEvidence& evidence);

}  // namespace salsa::harness
