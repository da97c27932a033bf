// GridBounds: the axis-aligned world-frame rectangle a grid must cover.
#pragma once

namespace salsa::mapping {

struct GridBounds {
  double min_x_m = 0.0;  // world frame, metres
  double min_y_m = 0.0;
  double max_x_m = 10.0;
  double max_y_m = 10.0;
};

}  // namespace salsa::mapping
