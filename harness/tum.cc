#include "harness/tum.h"

#include <fmt/format.h>

#include <cmath>

namespace salsa::harness {

std::string FormatTum(const std::vector<TumPose>& poses) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& p : poses) {
    out += fmt::format("{:.6f} {:.9f} {:.9f} 0 0 0 {:.9f} {:.9f}\n", p.t_s, p.x_m, p.y_m,
                       std::sin(p.theta_rad / 2), std::cos(p.theta_rad / 2));
  }
  return out;
}

}  // namespace salsa::harness
