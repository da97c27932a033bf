// RunPipeline: the whole loop of `salsa run` (DESIGN.md "Data flow"): the
// simulator drives the path, renders the stereo pair and casts the laser
// through the scenario's faults, and a TickProcessor (tick_processor.h)
// processes each tick: predict, frame step and update, grids.
//
// Threads (PipelineOptions::threads): with 2 (the default) the simulation,
// which owns the GL context, stays on the calling thread and renders up to a
// few ticks ahead while a second thread processes the ticks in order; with 1
// every tick is simulated and processed on the calling thread, in the same
// order (what `salsa sweep run -j J` asks of each trial when J > 1, so J
// trials keep J cores busy without contending). The processing consumes the
// simulation's output and never feeds back, so the results are identical.
#pragma once

#include <filesystem>
#include <functional>

#include "core/slam/ekf_slam.h"
#include "harness/run_data.h"
#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

class FrontEndCache;

struct PipelineOptions {
  int detection_panels = 3;         // frames whose detector stages are written
  std::filesystem::path panel_dir;  // where (empty: none written)
  int threads = 2;                  // 1: simulate and process on one thread; 2: on two
  // Called (on the processing thread) with each panel file's path before it is
  // written: `salsa run` records it and polls Ctrl-C there. May throw.
  std::function<void(const std::filesystem::path&)> before_panel_file;
  // The front-end cache (README "Front-end cache"), or null. After a hit
  // (Load true) no frame is rendered, detected or matched: each camera tick
  // takes its frame's entry and the panels are copied from it; otherwise the
  // run adds every frame and commits the entry at the end.
  FrontEndCache* frontend_cache = nullptr;
};

// Runs the scenario; `ekf` receives every prediction and update and is left
// in its final state for the report (smoothing, landmarks).
RunData RunPipeline(const Scenario& scenario, sim::World& world, slam::EkfSlam& ekf,
                    const PipelineOptions& options);

}  // namespace salsa::harness
