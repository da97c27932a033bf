// WriteRunOutputs: everything `salsa run` writes beside report.json (README
// "What a run writes"): trajectories (TUM), maps (ROS map_server), the
// measurement logs, landmarks.csv, the loop-closure evidence and the figures.
#pragma once

#include "core/slam/ekf_slam.h"
#include "harness/output_dir.h"
#include "harness/run_data.h"
#include "harness/run_metrics.h"
#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

void WriteRunOutputs(const OutputDir& out, const Scenario& scenario, const sim::World& world,
                     const RunData& data, const RunScores& scores);

}  // namespace salsa::harness
