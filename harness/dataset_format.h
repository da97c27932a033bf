// The dataset folder `salsa record` writes and `salsa replay` reads (README
// "Datasets", DESIGN.md "Datasets"): the format's name, its per-tick and
// per-frame CSV files' headers and rows, and index.json's fault record. Every
// number is written in its shortest exact form (FormatNumberExact), so a
// replay reads back bit for bit what the recording run's sensors handed on.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "harness/metrics/fault_metrics.h"
#include "harness/sensor_loop.h"
#include "sim/frame.h"

namespace salsa::harness {

inline constexpr const char* kDatasetFormat = "salsa-record-2";

// ticks.csv: one row per drive tick (tick 0 the start pose): the exact pose
// and increment, the odometry reading, which sensors fire, the frame index,
// and whether a kidnap carried the robot before the tick.
inline constexpr const char* kTicksHeader =
    "tick,t_s,distance_m,x_m,y_m,theta_rad,truth_drot1_rad,truth_dtrans_m,truth_drot2_rad,"
    "drot1_rad,dtrans_m,drot2_rad,camera,laser,camera_frame,kidnapped";
std::string TicksRow(const Tick& t);

// visible.csv: per frame, the feature objects in the left image (sim::VisibleObject).
inline constexpr const char* kVisibleHeader =
    "frame,object,pixel_area,bbox_x,bbox_y,bbox_w,bbox_h,in_image_fraction,depth_m";
std::string VisibleRows(int frame, const std::vector<sim::VisibleObject>& visible);

// objects_moved.csv: an object_moved fault's new place, from the tick it acts at.
inline constexpr const char* kObjectsMovedHeader = "tick,object,x_m,y_m,z_m";

// index.json "faults": what the recording's faults did (FaultCounts), and
// "moves": the object_moved faults that fired.
nlohmann::ordered_json FaultCountsJson(const FaultCounts& c);
nlohmann::ordered_json MovesJson(const std::vector<ObjectMove>& moves);

}  // namespace salsa::harness
