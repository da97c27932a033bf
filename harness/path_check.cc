#include "harness/path_check.h"

#include <fmt/format.h>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

std::string Where(const sim::Waypoint& w) { return fmt::format("({:.3f}, {:.3f})", w.x_m, w.y_m); }

}  // namespace

void ValidatePathInWorld(const Scenario& sc, const sim::World& world) {
  const double r = sc.robot.radius_m;
  const std::string file = sc.file.string();
  const sim::Pose2D start = sc.robot.start;
  if (auto b = world.FindBlocker(start, start, r)) {
    throw InputError(fmt::format("{}: robot.start {} is within robot.radius_m = {} of {}", file,
                                 Where({start.x_m, start.y_m}), r, b->Describe()));
  }
  sim::Pose2D prev = start;
  std::string prev_name = "robot.start";
  for (std::size_t i = 0; i < sc.path.size(); ++i) {
    const sim::Waypoint& w = sc.path[i];
    const sim::Pose2D p{w.x_m, w.y_m, 0.0};
    const std::string name = fmt::format("path[{}]", i);
    if (auto b = world.FindBlocker(p, p, r)) {
      throw InputError(fmt::format("{}: waypoint {} {} is inside or within robot.radius_m = {} of {}",
                                   file, name, Where(w), r, b->Describe()));
    }
    if (auto b = world.FindBlocker(prev, p, r)) {
      throw InputError(fmt::format("{}: the path segment from {} to waypoint {} {} passes through {}",
                                   file, prev_name, name, Where(w), b->Describe()));
    }
    prev = p;
    prev_name = name;
  }
}

}  // namespace salsa::harness
