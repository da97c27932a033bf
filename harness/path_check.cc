#include "harness/path_check.h"

#include <fmt/format.h>

#include <cmath>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

std::string Where(const sim::Waypoint& w) {
  return fmt::format("({:.3f}, {:.3f})", w.x_m, w.y_m);
}

// "walls span x [a, b] m, y [c, d] m at laser height", for every message that
// places something outside them.
std::string WallSpan(const sim::PlaneExtent& e) {
  return fmt::format("walls span x [{:.2f}, {:.2f}] m, y [{:.2f}, {:.2f}] m at laser height",
                     e.min_x_m, e.max_x_m, e.min_y_m, e.max_y_m);
}

sim::PlaneExtent ExtentOf(const Scenario& sc, const sim::World& world) {
  const auto extent = world.LaserPlaneExtent();
  if (!extent) {
    throw InputError(
        fmt::format("{}: laser.height_m = {}: no geometry of the scene {} crosses the laser plane; "
                    "the laser and the "
                    "occupancy grids need walls there (a scene of only a floor, or walls lower "
                    "than the laser?)",
                    sc.file.string(), sc.laser.height_m, sc.scene_path.string()));
  }
  return *extent;
}

void CheckInside(const Scenario& sc, const sim::PlaneExtent& e, const sim::Waypoint& w,
                 const std::string& name) {
  if (e.Contains(w.x_m, w.y_m)) return;
  throw InputError(fmt::format("{}: {} {} is outside the scene, whose {}", sc.file.string(), name,
                               Where(w), WallSpan(e)));
}

}  // namespace

void ValidateSceneForRun(const Scenario& sc, const sim::World& world) {
  const std::string scene = sc.scene_path.string();
  if (world.features().empty()) {
    throw InputError(fmt::format(
        "{}: the scene has no feature_ body: nothing to detect, map or score (name each "
        "salient object's body feature_<name>; docs/DESIGN.md, the scene contract)",
        scene));
  }
  if (!world.HasFloor()) {
    throw InputError(
        fmt::format("{}: the scene has no floor (a plane, or a geom or body named 'floor'): the "
                    "cameras would see the void below the walls",
                    scene));
  }
  const sim::PlaneExtent e = ExtentOf(sc, world);
  for (const auto& f : world.features()) {
    const Eigen::Vector3d& p = f.position_world;
    if (!e.Contains(p.x(), p.y())) {
      throw InputError(
          fmt::format("{}: body '{}' at ({:.2f}, {:.2f}) lies outside the scene, whose {}", scene,
                      f.body_name, p.x(), p.y(), WallSpan(e)));
    }
  }
}

void ValidatePoseInWorld(const Scenario& sc, const sim::World& world, const sim::Pose2D& pose,
                         const std::string& what) {
  const sim::PlaneExtent e = ExtentOf(sc, world);
  if (!std::isfinite(pose.theta_rad)) {
    throw InputError(fmt::format("{}: the heading must be a finite number of degrees", what));
  }
  const sim::Waypoint w{pose.x_m, pose.y_m};
  if (!e.Contains(w.x_m, w.y_m)) {
    throw InputError(fmt::format("{} {} is outside the scene {}, whose {}", what, Where(w),
                                 sc.scene_path.string(), WallSpan(e)));
  }
  if (auto b = world.FindBlocker(pose, pose, sc.robot.radius_m)) {
    throw InputError(fmt::format("{} {} is inside or within robot.radius_m = {} of {}", what,
                                 Where(w), sc.robot.radius_m, b->Describe()));
  }
}

void ValidatePathInWorld(const Scenario& sc, const sim::World& world) {
  const double r = sc.robot.radius_m;
  const std::string file = sc.file.string();
  const sim::Pose2D start = sc.robot.start;
  const sim::PlaneExtent extent = ExtentOf(sc, world);
  const double cells = sim::TruthGridCells(extent, sc.grid.cell_m);
  if (!(cells <= sim::kMaxTruthGridCells)) {
    throw InputError(
        fmt::format("{}: grid.cell_m = {}: the scene's {:.1f} m x {:.1f} m need {:.0f} cells, more "
                    "than the limit of {:.0f}",
                    file, sc.grid.cell_m, extent.max_x_m - extent.min_x_m,
                    extent.max_y_m - extent.min_y_m, cells, sim::kMaxTruthGridCells));
  }
  CheckInside(sc, extent, {start.x_m, start.y_m}, "robot.start");
  for (std::size_t i = 0; i < sc.path.size(); ++i)
    CheckInside(sc, extent, sc.path[i], fmt::format("path[{}]", i));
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
      throw InputError(
          fmt::format("{}: waypoint {} {} is inside or within robot.radius_m = {} of {}", file,
                      name, Where(w), r, b->Describe()));
    }
    if (auto b = world.FindBlocker(prev, p, r)) {
      throw InputError(
          fmt::format("{}: the path segment from {} to waypoint {} {} passes through {}", file,
                      prev_name, name, Where(w), b->Describe()));
    }
    prev = p;
    prev_name = name;
  }
}

}  // namespace salsa::harness
