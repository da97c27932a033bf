// The end of `salsa run` and `salsa replay`, the same for both: score what the
// run collected, write its outputs (every one, or report.json, junit.xml and
// nees_pose.csv with `--outputs report`), report.json last, and print the
// summary table, the stage timings and the verdict.
#pragma once

#include <functional>
#include <vector>

#include "core/slam/ekf_slam.h"
#include "harness/output_dir.h"
#include "harness/run_data.h"
#include "harness/run_report.h"
#include "harness/scenario.h"
#include "sim/egl_context.h"
#include "sim/frame.h"

namespace salsa::harness {

struct RunConclusion {
  const std::vector<sim::FeatureObject>& objects;  // where the feature objects are at the end
  const sim::RendererInfo& renderer;
  bool all_outputs = true;
  // Called with the report before it is written (provenance notes).
  std::function<void(Report&)> amend;
};

// kExitPassed when every threshold holds, else kExitThresholdMissed. Polls
// Ctrl-C between files (InterruptedError).
int ConcludeRun(const OutputDir& out, const Scenario& scenario, const slam::EkfSlam& ekf,
                const RunData& data, const RunConclusion& how);

}  // namespace salsa::harness
