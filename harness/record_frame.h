// One frame of a `salsa record` dataset: the stereo pair, depth and object ids
// as PNG files (README "Datasets").
#pragma once

#include <opencv2/core.hpp>

#include "harness/output_dir.h"
#include "sim/frame.h"

namespace salsa::harness {

// Object ids as a 16-bit image: stored value = id + 16 (ids >= -16 fit).
cv::Mat ObjectIdsPng(const cv::Mat& object_ids);

// left/NNNNNN.png, right/, depth/ (16-bit mm), object_ids/ (16-bit, id + 16).
void WriteRecordFrame(const OutputDir& out, int frame_index, const sim::StereoFrame& frame);

}  // namespace salsa::harness
