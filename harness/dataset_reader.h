// Reading a dataset folder written by `salsa record` (dataset_format.h) for
// `salsa replay`: index.json, the scenario it was recorded with, the per-tick
// stream, the scans, the frames' truth and the truth grid, and each stereo
// frame on demand. Every file is checked against index.json and the others
// (counts, ticks, sizes), and every count is bounded before anything is
// allocated for it: a missing, truncated, corrupted or foreign file is an
// InputError naming the file (and the line), never a crash or a wrong number.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/metrics/fault_metrics.h"
#include "harness/overrides.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "sim/frame.h"
#include "sim/truth_grid.h"

namespace salsa::harness {

// The most truth-grid cells a dataset may hold (20 000 x 20 000).
inline constexpr std::int64_t kDatasetMaxGridCells = 400'000'000;

struct DatasetIndex {
  std::filesystem::path dir;
  std::string scenario_name;        // the recorded scenario's name
  std::vector<Override> overrides;  // the --set the recording was made with
  std::int64_t ticks = 0;
  int frames = 0;  // camera ticks (frames handed on may be fewer: camera_dropout)
  int scans = 0;   // scans handed on
  int width_px = 0, height_px = 0, beams = 0;
  sim::TruthGrid truth_grid;  // the geometry; `occupied` filled by ReadDatasetStreams
  FaultCounts faults;
  std::vector<ObjectMove> moves;
  nlohmann::ordered_json renderer;  // provenance.renderer: what rendered the images
};

// index.json (format salsa-record-2). InputError when the folder, index.json
// or one of its fields is missing or malformed, or another format (an older
// salsa's recording: record it again).
DatasetIndex ReadDatasetIndex(const std::filesystem::path& dir);

// The recorded scenario: the dataset's scenario.yaml with the recorded
// overrides and then `overrides` applied; its name the recorded one.
Scenario LoadDatasetScenario(const DatasetIndex& index, const std::vector<Override>& overrides);

struct DatasetStreams {
  std::vector<Tick> ticks;                                   // ticks.csv, index = tick
  std::map<std::int64_t, int> frame_at_tick;                 // frames.csv: frames handed on
  std::map<std::int64_t, std::vector<double>> scan_at_tick;  // scans.csv: noisy ranges
  std::map<int, std::vector<sim::VisibleObject>> visible;    // visible.csv, by frame
  std::vector<sim::FeatureObject> objects;                   // objects.csv: at the start
  // objects_moved.csv: at a tick, (object index, new world position).
  std::map<std::int64_t, std::vector<std::pair<int, Eigen::Vector3d>>> moved;
  sim::TruthGrid truth_grid;  // index.truth_grid with truth_grid.pgm's cells
};

// Every CSV file and the truth grid, checked against `index` and `scenario`
// (its laser's beams, its camera's size).
DatasetStreams ReadDatasetStreams(const DatasetIndex& index, const Scenario& scenario);

// Frame `frame` taken at `tick`: the left and right images and the object-id
// mask (CV_32S) from their PNGs, checked against the camera's size; `visible`
// and the pose from the streams. No depth (replay scores nothing with it).
sim::StereoFrame ReadDatasetFrame(const DatasetIndex& index, const DatasetStreams& streams,
                                  int frame, const Tick& tick);

}  // namespace salsa::harness
