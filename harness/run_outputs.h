// WriteRunOutputs: everything `salsa run` writes beside report.json (README
// "What a run writes"): trajectories (TUM), maps (ROS map_server), the
// measurement logs, landmarks.csv, the loop-closure evidence and the figures.
#pragma once

#include "core/slam/ekf_slam.h"
#include "harness/output_dir.h"
#include "harness/run_data.h"
#include "harness/run_metrics.h"
#include "harness/scenario.h"
#include "sim/frame.h"

namespace salsa::harness {

// Polls Ctrl-C (interrupt.h) before each file: a signal while the outputs are
// written stops the run (InterruptedError) with the files so far complete.
void WriteRunOutputs(const OutputDir& out, const Scenario& scenario,
                     const std::vector<sim::FeatureObject>& feature_objects, const RunData& data,
                     const RunScores& scores);

// nees_pose.csv alone (`run --outputs report`; WriteRunOutputs writes it too).
void WriteNeesCsv(const OutputDir& out, const RunData& data);

// The names a run writes at the top of its folder (loop_closures/ and
// detection/ hold the rest), report.json, junit.xml and index.html included:
// checked against the scenario and scene files before the run, removed with
// the previous run's outputs (output_dir.h).
const std::vector<std::string>& RunOutputNames();

}  // namespace salsa::harness
