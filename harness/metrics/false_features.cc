#include "harness/metrics/false_features.h"

#include <array>
#include <cassert>

namespace salsa::harness {

void FalseFeatureCounts::Add(FalseSurface s) {
  switch (s) {
    case FalseSurface::kPartObject:
      ++part_object;
      break;
    case FalseSurface::kWall:
      ++wall;
      break;
    case FalseSurface::kFloor:
      ++floor;
      break;
    case FalseSurface::kOther:
      ++other;
      break;
    case FalseSurface::kNothing:
      ++nothing;
      break;
  }
}

const char* ToString(FalseSurface s) {
  switch (s) {
    case FalseSurface::kPartObject:
      return "part_of_object";
    case FalseSurface::kWall:
      return "wall";
    case FalseSurface::kFloor:
      return "floor";
    case FalseSurface::kOther:
      return "other";
    case FalseSurface::kNothing:
      return "nothing";
  }
  return "nothing";
}

FalseSurface SurfaceUnder(const cv::Mat& mask, const cv::Mat& object_ids) {
  assert(mask.type() == CV_8U && object_ids.type() == CV_32S && mask.size() == object_ids.size());
  // Indexed as FalseSurface.
  std::array<long, 5> count{};
  for (int r = 0; r < mask.rows; ++r) {
    const unsigned char* m = mask.ptr<unsigned char>(r);
    const int* id = object_ids.ptr<int>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (m[c] == 0) continue;
      const int v = id[c];
      const FalseSurface s = v >= 0    ? FalseSurface::kPartObject
                             : v == -2 ? FalseSurface::kWall
                             : v == -4 ? FalseSurface::kFloor
                             : v == -3 ? FalseSurface::kOther
                                       : FalseSurface::kNothing;
      ++count[static_cast<int>(s)];
    }
  }
  int best = 0;  // a strict > keeps the earlier surface on a tie
  for (int s = 1; s < 5; ++s)
    if (count[s] > count[best]) best = s;
  if (count[best] == 0) return FalseSurface::kNothing;
  return static_cast<FalseSurface>(best);
}

}  // namespace salsa::harness
