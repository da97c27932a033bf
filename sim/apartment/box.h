// Axis-aligned boxes in the world frame: every solid the generator places is
// one (walls, furniture parts, posters); objects turn in quarter turns only.
#pragma once

#include <algorithm>
#include <array>

namespace salsa::sim::apartment {

struct Box {
  std::array<double, 3> lo{0, 0, 0};  // minimum corner x, y, z, metres
  std::array<double, 3> hi{0, 0, 0};  // maximum corner

  static Box FromCentre(double cx, double cy, double cz, double hx, double hy, double hz) {
    return Box{{cx - hx, cy - hy, cz - hz}, {cx + hx, cy + hy, cz + hz}};
  }
  double Centre(int axis) const { return 0.5 * (lo[axis] + hi[axis]); }
  double Half(int axis) const { return 0.5 * (hi[axis] - lo[axis]); }
  // Open overlap (touching faces do not count), with `gap` metres added around this box.
  bool Overlaps(const Box& o, double gap = 0.0) const {
    for (int a = 0; a < 3; ++a) {
      if (lo[a] - gap >= o.hi[a] || o.lo[a] >= hi[a] + gap) return false;
    }
    return true;
  }
  Box Union(const Box& o) const {
    Box u;
    for (int a = 0; a < 3; ++a) {
      u.lo[a] = std::min(lo[a], o.lo[a]);
      u.hi[a] = std::max(hi[a], o.hi[a]);
    }
    return u;
  }
};

}  // namespace salsa::sim::apartment
