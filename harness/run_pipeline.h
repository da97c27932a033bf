// RunPipeline: the whole loop of `salsa run` (DESIGN.md "Data flow"). Per tick:
// predict with odometry (and dead-reckon with the same increment); on camera
// ticks render, detect (left) while the right image's SIFT runs on the other
// core, measure with stereo, update; on laser ticks integrate the grids at the
// estimated and the dead-reckoned pose. The results are identical to a
// single-threaded run: the two parallel tasks share no state.
#pragma once

#include <filesystem>

#include "core/slam/ekf_slam.h"
#include "harness/run_data.h"
#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

struct PipelineOptions {
  int detection_panels = 3;                 // frames whose detector stages are written
  std::filesystem::path panel_dir;          // where (empty: none written)
};

// Runs the scenario; `ekf` receives every prediction and update and is left
// in its final state for the report (smoothing, landmarks).
RunData RunPipeline(const Scenario& scenario, sim::World& world, slam::EkfSlam& ekf,
                    const PipelineOptions& options);

}  // namespace salsa::harness
