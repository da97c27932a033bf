// The front-end cache's frames file (README "Front-end cache"): per camera
// frame, what the back end and the truth scoring take from the front end — the
// salient features' boxes, keypoints and descriptors, the stereo observations
// in full (range, bearing, covariance, descriptors, row points), the truth
// object behind each observation and the frame's detection-metric sums.
//
// And per laser scan the exact ranges and the geoms hit (the seed's range
// noise is drawn on top at each use: sim::AddRangeNoise).
//
// Layout: magic "SALSAFE\n", format version (u32), the key text, the frame
// count, the frames, the scan count, the scans, then a 64-bit checksum of
// every byte before it (FNV-1a's step over 8-byte words, then the tail's bytes). Numbers
// in this machine's byte order (the key holds the salsa build, so an entry is
// never read by another build).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/pipeline/frame_step.h"
#include "harness/metrics/detection_metrics.h"

namespace salsa::harness {

inline constexpr unsigned kFrontEndCacheFormat = 1;

struct CachedFrame {
  int camera_frame = -1;
  // detection.features hold bbox, keypoints and descriptors (no masks, no
  // contours); detection.candidates is empty; the funnel counts are kept.
  pipeline::FrameMeasurement measured;
  std::vector<int> truth_index;  // per observation: the feature object behind it, or -1
  DetectionMetrics detection;    // this frame's sums (DetectionAccumulator::Add)
};

struct CachedScan {
  std::int64_t tick = 0;                // the drive tick it was taken at
  std::vector<double> truth_ranges_m;   // per beam, NaN: no return
  std::vector<std::int32_t> hit_geoms;  // per beam, -1: no return
};

struct FrontEndData {
  std::vector<CachedFrame> frames;  // in camera-frame order
  std::vector<CachedScan> scans;    // in tick order
};

std::string SerializeFrontEndFrames(const std::string& key_text, const FrontEndData& data);

// Throws BinaryFormatError (harness/io/binary_io.h) saying what is wrong: a
// truncated or corrupted file, another format version, another key, counts
// or values out of range. `verify_checksum` false reads past a bad hash (the
// fuzz target's way to reach the parser).
FrontEndData ParseFrontEndFrames(std::string_view bytes, const std::string& key_text,
                                 bool verify_checksum = true);

}  // namespace salsa::harness
