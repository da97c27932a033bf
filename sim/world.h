// The simulated world: a scene file with the robot added, rendered off-screen
// through EGL and swept by the laser. Fixed model apart from mutable state: the
// only state is the robot pose.
#pragma once

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera_mount.h"
#include "sim/camera_options.h"
#include "sim/egl_context.h"
#include "sim/frame.h"
#include "sim/laser_options.h"
#include "sim/pose.h"
#include "sim/random.h"
#include "sim/truth_grid.h"

namespace salsa::sim {

// The range noise of World::CastLaser: one draw of N(0, sigma_m) per beam, in
// beam order, for every beam; ranges_m = max(0, truth + draw) where the beam
// has a return, NaN where not. ranges_m and truth_ranges_m must be one size.
void AddRangeNoise(LaserScan* scan, double sigma_m, GaussianStream& noise);

struct WorldOptions {
  StereoCameraOptions camera;  // the stereo camera on the robot
  LaserOptions laser;          // the laser on the robot
  // False: no EGL context and no GL resources (the laser, the geometry and the
  // truth work; RenderStereo throws std::logic_error). A front-end cache hit
  // needs no images.
  bool render = true;

  // nullopt when valid, else the first broken field ("camera.width_px ...").
  std::optional<std::string> Validate() const;
};

// The first thing in the way of a straight drive at laser height.
struct Blocker {
  int geom_id = -1;       // MuJoCo geom id
  std::string geom_name;  // may be empty (unnamed geom)
  std::string body_name;  // the geom's body ("world" for worldbody geoms)
  double clearance_m =
      0;  // smallest distance from the segment to the geom's cross-section (0: crosses it)

  // "geom 'wall_a' of body 'world'" or "unnamed geom 12 of body 'feature_fridge'".
  std::string Describe() const;
};

// An axis-aligned rectangle in the world's x-y plane, metres.
struct PlaneExtent {
  double min_x_m, min_y_m, max_x_m, max_y_m;
  bool Contains(double x_m, double y_m) const {
    return x_m >= min_x_m && x_m <= max_x_m && y_m >= min_y_m && y_m <= max_y_m;
  }
};

// The largest truth grid a scene and a cell size may ask for: 25 million cells
// (a 50 m x 50 m scene at 1 cm, 500 m x 500 m at 10 cm), 25 MB.
inline constexpr double kMaxTruthGridCells = 25e6;
// The cells of the truth grid over `e` at `cell_m` (one free cell of margin each side).
inline double TruthGridCells(const PlaneExtent& e, double cell_m) {
  return (std::ceil((e.max_x_m - e.min_x_m) / cell_m) + 3) *
         (std::ceil((e.max_y_m - e.min_y_m) / cell_m) + 3);
}

class World {
 public:
  // Loads scene_xml and adds the robot through a virtual wrapper file that
  // <include>s it (the scene file is never edited; its texture paths stay
  // relative to it). The robot is the mocap body "robot" with cameras
  // "robot_camera_left"/"robot_camera_right" and site "robot_laser"; its one
  // geom is in group 3 (not rendered) and is excluded from laser rays.
  // Throws InputError for invalid options, a missing file, or a MuJoCo compile
  // error (MuJoCo's message passed on); EnvironmentError when EGL or OpenGL fail.
  static World Load(const std::filesystem::path& scene_xml, const WorldOptions& options);

  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Moves the robot (mocap body) and updates kinematics and cameras.
  void SetRobotPose(const Pose2D& pose);
  Pose2D robot_pose() const;

  // Faults (harness/fault_injector.h): the world changed mid-run.
  // Every light of the scene, the headlight included, at `factor` times its
  // loaded intensity (1 restores it). factor in [0, 2], else std::invalid_argument.
  void SetLightScale(double factor);
  // Moves feature body `body_name` by (dx_m, dy_m) in the world x-y plane: its
  // geoms render, block and reflect the laser at the new place, and features()
  // reports the new position. std::invalid_argument when no feature_ body has
  // that name.
  void MoveFeature(const std::string& body_name, double dx_m, double dy_m);

  // Renders left RGB + depth + segmentation and right RGB at the current pose.
  // std::logic_error when loaded without rendering (WorldOptions::render).
  StereoFrame RenderStereo();

  // One scan at the current pose; range noise drawn from `noise` (exactly one
  // sample per beam, hit or not, so the stream advances the same either way).
  LaserScan CastLaser(GaussianStream& noise) const;
  // The exact ranges only (no noise drawn): ranges_m == truth_ranges_m; then
  // AddRangeNoise gives what CastLaser would have.
  LaserScan CastLaserNoiseFree() const;

  // Every body named feature_<name>, in body-id order; object_ids index this.
  const std::vector<FeatureObject>& features() const;

  // R_world_body: the body frame's axes (columns) in world coordinates, at the
  // current state (static bodies never move). body_id in [0, nbody), else
  // std::out_of_range. E.g. a poster's outward normal is its body z axis by the
  // scene convention (DESIGN.md, scene contract).
  Eigen::Matrix3d BodyRotationWorld(int body_id) const;

  // The bounds of the scene's cross-sections with the laser plane (robot
  // excluded), or nullopt when nothing crosses it (a scene of only a floor, a
  // laser above the walls).
  std::optional<PlaneExtent> LaserPlaneExtent() const;

  // Occupancy of the scene geometry at the laser height. InputError when
  // cell_m is not > 0, when nothing crosses the laser plane, or when the grid
  // would have more than kMaxTruthGridCells cells.
  TruthGrid RasterizeTruthGrid(double cell_m = 0.1) const;

  // The first geom (robot excluded, at any height from 5 cm above the floor
  // to the camera's: a table top blocks as its legs do) that a disc of radius
  // clearance_m swept from a to b would touch, or nullopt when the way is
  // clear. A point inside an obstacle counts as blocked (a == b allowed).
  std::optional<Blocker> FindBlocker(const Pose2D& a, const Pose2D& b, double clearance_m) const;
  // Convenience wrapper: true when blocked; *what (if not null) gets Describe().
  bool SegmentBlocked(const Pose2D& a, const Pose2D& b, double clearance_m,
                      std::string* what = nullptr) const;

  CameraIntrinsics intrinsics() const;
  // Where the cameras "robot_camera_left"/"robot_camera_right" sit on the
  // robot: StereoMountOf(options().camera), the mount the MJCF was written from.
  StereoMount camera_mount() const;
  const WorldOptions& options() const;
  // The EGL and GL strings; egl_platform "none" when loaded without rendering.
  const RendererInfo& renderer() const;
  // Non-fatal problems found while loading, e.g. "scene has no feature_ body".
  const std::vector<std::string>& warnings() const;

  // MuJoCo names, for tools and tests.
  std::string GeomName(int geom_id) const;
  std::string BodyName(int body_id) const;
  // The name of the top-level body (a child of the world body) the geom belongs
  // to, e.g. "sofa_0" for any geom of the sofa; "world" for worldbody geoms.
  std::string GeomRootBodyName(int geom_id) const;
  // The object-id class of a geom: feature index, kWall, kOther or kFloor
  // (robot geoms: kNone).
  int GeomClass(int geom_id) const;
  // True when some geom is a floor (a plane, or a geom or body named "floor").
  bool HasFloor() const;

  struct Impl;  // internal (sim/world_impl.h)

 private:
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace salsa::sim
