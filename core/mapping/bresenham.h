// Bresenham line traversal between two grid cells.
#pragma once

#include <cstdlib>

namespace salsa::mapping {

// Calls visit(x, y) for every cell of the 8-connected Bresenham line from
// (x0, y0) to (x1, y1), in order from the start, the end cell excluded.
// Returns without a call when the two cells are the same.
template <typename Visit>
void TraceLineExclusive(int x0, int y0, int x1, int y1, Visit&& visit) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int x = x0, y = y0;
  while (x != x1 || y != y1) {
    visit(x, y);
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

}  // namespace salsa::mapping
