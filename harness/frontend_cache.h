// FrontEndCache: one entry of a front-end cache folder (README "Front-end
// cache"). DIR/<key hash>/ holds key.txt (the key's text), frames.bin
// (frontend_cache_format.h: the frames and the exact laser scans),
// renderer.json (the renderer that made the images), left/NNNNNN.jpg (the left images, read only
// for the figures of landmarks and loop closures) and panels/ (the detection panels of the run that
// built it). An entry is built in a staging folder beside it and renamed into place whole: a reader
// sees a whole entry or none; two trials building one entry at once both finish, the first rename
// wins.
//
// Threads: Load and Commit on the calling thread, AddScan on the simulation
// thread (scans in tick order), Add on the processing thread (frames in
// order); the two touch different members. The loaded entry is read-only.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/frontend_cache_format.h"
#include "harness/frontend_cache_key.h"

namespace salsa::harness {

class FrontEndCache {
 public:
  // `dir` is created when missing (EnvironmentError when it cannot be).
  FrontEndCache(std::filesystem::path dir, FrontEndKey key);
  ~FrontEndCache();
  FrontEndCache(const FrontEndCache&) = delete;
  FrontEndCache& operator=(const FrontEndCache&) = delete;

  // Reads the entry for the key, which must hold frames 0..expected_frames-1
  // and expected_scans scans. False when there is none. A damaged entry (truncated or corrupted
  // files, another format or key, frames missing) is removed, `*problem` says why, and false is
  // returned: the run then builds it again.
  bool Load(int expected_frames, std::size_t expected_scans, std::string* problem);
  bool hit() const { return hit_; }
  // The frame's entry (hit() only); nullptr when it has none.
  const CachedFrame* Frame(int camera_frame) const;
  // The exact scan taken at drive tick `tick` (hit() only); nullptr when none.
  const CachedScan* Scan(std::int64_t tick) const;
  // renderer.json's text: what rendered the entry's images.
  const std::string& renderer_json() const { return renderer_json_; }
  // The left image of a frame as stored (JPEG), for figures only.
  cv::Mat LeftImage(int camera_frame) const;
  // The panels of the run that built the entry: frame_NNNNN/ folders.
  std::filesystem::path panels_path() const { return entry_ / "panels"; }

  // Building, on a miss: each frame in order with its left image (written at
  // once), then Commit with the folder the run's panels went to (may be empty
  // or absent). EnvironmentError when the cache folder cannot be written.
  void Add(CachedFrame frame, const cv::Mat& left_bgr);
  void AddScan(std::int64_t tick, const std::vector<double>& truth_ranges_m,
               const std::vector<int>& hit_geoms);
  // panel_dir may be staging_panels_path(): panels written straight into the
  // entry being built (a run that writes no panels of its own).
  void Commit(const std::filesystem::path& panel_dir, const std::string& renderer_json);
  std::filesystem::path staging_panels_path() { return StagingPath() / "panels"; }

  const FrontEndKey& key() const { return key_; }
  const std::filesystem::path& entry_path() const { return entry_; }

 private:
  std::filesystem::path StagingPath();

  std::filesystem::path dir_, entry_, staging_;
  FrontEndKey key_;
  bool hit_ = false;
  std::map<int, CachedFrame> loaded_;
  std::map<std::int64_t, CachedScan> loaded_scans_;
  std::string renderer_json_;
  FrontEndData building_;
};

// A copy of `m` without what the cache does not keep (masks, contours,
// candidates, the stereo matcher's per-feature result).
pipeline::FrameMeasurement ForCache(const pipeline::FrameMeasurement& m);

}  // namespace salsa::harness
