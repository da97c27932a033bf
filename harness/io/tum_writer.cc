#include "harness/io/tum_writer.h"

#include <cmath>
#include <cstdio>

#include "core/geometry/angles.h"
#include "harness/io/atomic_file.h"

namespace salsa::harness {

std::string FormatTumTrajectory(const std::vector<TimedPose>& poses) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const TimedPose& p : poses) {
    const double half = 0.5 * geometry::WrapAngle(p.pose.theta_rad);
    std::snprintf(line, sizeof line, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", p.t_s, p.pose.x_m,
                  p.pose.y_m, 0.0, 0.0, 0.0, std::sin(half), std::cos(half));
    out += line;
  }
  return out;
}

void WriteTumTrajectory(const std::filesystem::path& path, const std::vector<TimedPose>& poses) {
  WriteFileAtomically(path, FormatTumTrajectory(poses));
}

}  // namespace salsa::harness
