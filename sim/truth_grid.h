// Ground-truth occupancy at the laser height, rasterised from the scene's own
// geometry (not from laser scans).
#pragma once

#include <cstdint>
#include <vector>

namespace salsa::sim {

// Cell (ix, iy) covers [origin_x + ix*cell, origin_x + (ix+1)*cell) x
// [origin_y + iy*cell, ...). Row iy grows with world +y (row 0 is the lowest y;
// flip it for an image). A cell is occupied (1) when the cross-section of any
// non-robot geom with the plane z = laser height overlaps the cell's square by
// more than a sliver (1e-9 m), so walls thinner than a cell still show.
struct TruthGrid {
  double cell_m = 0.1;                 // cell side, metres
  double origin_x_m = 0.0;             // world x of the grid's low-x edge, metres
  double origin_y_m = 0.0;             // world y of the grid's low-y edge, metres
  int width = 0;                       // cells along x
  int height = 0;                      // cells along y
  std::vector<std::uint8_t> occupied;  // width*height, index iy*width + ix, 1 = occupied
  // Bounds of all cross-sections (the world's extent at laser height), metres.
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  bool Occupied(int ix, int iy) const { return Contains(ix, iy) && occupied[iy * width + ix] != 0; }
  int CellX(double x_m) const;  // floor((x - origin_x) / cell), may be outside the grid
  int CellY(double y_m) const;
};

}  // namespace salsa::sim
