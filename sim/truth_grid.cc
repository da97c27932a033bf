#include "sim/truth_grid.h"

#include <cmath>

namespace salsa::sim {

int TruthGrid::CellX(double x_m) const {
  return static_cast<int>(std::floor((x_m - origin_x_m) / cell_m));
}
int TruthGrid::CellY(double y_m) const {
  return static_cast<int>(std::floor((y_m - origin_y_m) / cell_m));
}

}  // namespace salsa::sim
