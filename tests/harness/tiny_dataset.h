// A tiny valid `salsa record` dataset (harness/dataset_format.h), built in
// memory: a 32 x 24 camera, 4 laser beams, two ticks (a frame and a scan at the
// first), one object moved at the second, a 2 x 2 truth grid. Shared by the
// dataset reader's unit tests and its fuzz target (tests/fuzz/fuzz_dataset.cc).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace salsa::harness::testing {

struct File {
  const char* name;
  std::string bytes;
};

inline void WriteBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

inline std::string Png(const cv::Mat& m) {
  std::vector<uchar> buf;
  cv::imencode(".png", m, buf);
  return std::string(buf.begin(), buf.end());
}

// The valid dataset: 32 x 24 camera, 4 beams, two ticks (a frame and a scan at
// the first), one object, a 2 x 2 truth grid.
inline std::vector<File> TinyDatasetFiles() {
  const std::string ticks_header =
      "tick,t_s,distance_m,x_m,y_m,theta_rad,truth_drot1_rad,truth_dtrans_m,truth_drot2_rad,"
      "drot1_rad,dtrans_m,drot2_rad,camera,laser,camera_frame,kidnapped\n";
  cv::Mat ids(24, 32, CV_16UC1, cv::Scalar(16 - 2));
  ids(cv::Rect(4, 4, 8, 8)).setTo(16);
  return {
      {"index.json",
       R"({"format": "salsa-record-2", "scenario": "fuzz", "overrides": ["seed=3"],
"ticks": 2, "frames": 1, "scans": 1, "camera": {"width_px": 32, "height_px": 24},
"laser": {"beams": 4}, "truth_grid": {"cell_m": 0.1, "origin_x_m": 0, "origin_y_m": 0,
"width": 2, "height": 2, "min_x_m": 0, "min_y_m": 0, "max_x_m": 0.2, "max_y_m": 0.2},
"faults": {"frames_dropped": 0, "frames_frozen": 0, "scans_dropped": 0, "spurious_returns": 0,
"noisy_frames": 0, "blurred_frames": 0, "dimmed_frames": 0, "objects_moved": 0, "kidnaps": 0,
"odometry_spikes": 0, "slip_ticks": 0}, "moves": [], "provenance": {"renderer": {}}})"},
      {"scenario.yaml",
       "scene: scene.xml\nrobot:\n  start: {x_m: 1, y_m: 1, heading_deg: 0}\npath:\n  - [1.1, 1]\n"
       "camera: {width_px: 32, height_px: 24}\nlaser: {beams: 4}\n"},
      {"ticks.csv", ticks_header + "0,0,0,1,1,0,0,0,0,0,0,0,1,1,0,0\n" +
                        "1,0.02,0.01,1.01,1,0,0,0.01,0,0,0.0101,0,0,0,-1,0\n"},
      {"frames.csv",
       "frame,tick,t_s,left,right,depth,object_ids,x_m,y_m,theta_rad\n"
       "0,0,0,left/000000.png,right/000000.png,depth/000000.png,object_ids/000000.png,1,1,0\n"},
      {"scans.csv", "scan,tick,t_s,r0,r1,r2,r3\n0,0,0,1.5,nan,2.25,0.75\n"},
      {"visible.csv",
       "frame,object,pixel_area,bbox_x,bbox_y,bbox_w,bbox_h,in_image_fraction,depth_m\n"
       "0,0,64,4,4,8,8,1,2.5\n"},
      {"objects.csv", "index,name,x_m,y_m,z_m\n0,feature_poster,3,1,1.2\n"},
      {"objects_moved.csv", "tick,object,x_m,y_m,z_m\n1,0,3,1.5,1.2\n"},
      {"truth_grid.pgm", std::string("P5\n2 2\n255\n") + std::string("\0\xfe\xfe\0", 4)},
      {"left/000000.png", Png(cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 200, 30)))},
      {"right/000000.png", Png(cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 190, 30)))},
      {"object_ids/000000.png", Png(ids)},
  };
}

// Writes the files into `dir` (created, with left/, right/, object_ids/).
inline void WriteTinyDataset(const std::filesystem::path& dir, const std::vector<File>& files) {
  for (const char* sub : {"left", "right", "object_ids"})
    std::filesystem::create_directories(dir / sub);
  for (const auto& f : files) WriteBytes(dir / f.name, f.bytes);
}

}  // namespace salsa::harness::testing
