// RunRecordedPipeline: the loop of `salsa replay`: a recorded dataset
// (dataset_reader.h) in place of the simulator — its ticks, its odometry
// readings, its scans and its stereo pairs exactly as the recording run's
// sensors handed them on — through the same TickProcessor as `salsa run`
// (tick_processor.h), so a replay of a recording gives the run's numbers.
// No MuJoCo, no EGL. Threads as RunPipeline: with 2, the PNGs are decoded on
// the calling thread while a second thread processes the ticks in order.
#pragma once

#include "core/slam/ekf_slam.h"
#include "harness/dataset_reader.h"
#include "harness/run_data.h"
#include "harness/run_pipeline.h"
#include "harness/scenario.h"

namespace salsa::harness {

// `scenario` from LoadDatasetScenario, `streams` from ReadDatasetStreams. The
// front-end cache is not used (options.frontend_cache must be null).
// stage_ms.render holds the time spent reading and decoding the frames.
RunData RunRecordedPipeline(const Scenario& scenario, const DatasetIndex& index,
                            const DatasetStreams& streams, slam::EkfSlam& ekf,
                            const PipelineOptions& options);

}  // namespace salsa::harness
