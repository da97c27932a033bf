// What the detector's false features lie on: the surface under most of a
// feature's pixels, from the simulator's object-id image (values as
// sim/frame.h: >= 0 a feature object, -1 nothing, -2 wall, -3 other geometry,
// -4 floor). Tells a user tuning precision which surfaces fool the detector.
#pragma once

#include <opencv2/core.hpp>

namespace salsa::harness {

// The surface under most of a false feature's pixels. kPartObject: the
// largest share is on one feature object, but below the true-feature overlap
// (the region spilled off it or spans two objects).
enum class FalseSurface { kPartObject, kWall, kFloor, kOther, kNothing };

// The surface's name as detection_report.json's false_features_on keys it:
// part_of_object, wall, floor, other, nothing.
const char* ToString(FalseSurface s);

// Counts of false features by FalseSurface.
struct FalseFeatureCounts {
  int part_object = 0;
  int wall = 0;
  int floor = 0;
  int other = 0;
  int nothing = 0;

  void Add(FalseSurface s);
  int Total() const { return part_object + wall + floor + other + nothing; }
};

// The surface under most of mask's pixels (CV_8U, non-zero on the feature, the
// size of object_ids, CV_32S; asserted). All feature objects' pixels count as
// one surface: a region half on two posters is kPartObject. Ties go to the
// earlier surface in FalseSurface's order; an empty mask is kNothing.
FalseSurface SurfaceUnder(const cv::Mat& mask, const cv::Mat& object_ids);

}  // namespace salsa::harness
