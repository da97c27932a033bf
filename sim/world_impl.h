// Internal: the state behind World, shared by world*.cc. Not part of the API.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/egl_context.h"
#include "sim/world.h"

namespace salsa::sim {

// A geom's outline where it crosses the plane z = laser height (world x-y),
// convex, counter-clockwise.
struct CrossSection {
  int geom_id = -1;
  std::vector<Eigen::Vector2d> polygon;
};

// A geom's local bounding box: centre and half sizes in the geom frame.
struct LocalBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

struct World::Impl {
  // Declared first so it is destroyed last: GL resources need the context.
  std::optional<EglContext> egl;  // none: loaded without rendering
  mjModel* m = nullptr;
  mjData* d = nullptr;
  mjvScene scn;
  mjvOption opt;
  mjrContext con;
  bool scene_made = false;
  bool context_made = false;

  WorldOptions options;
  std::filesystem::path scene_path;
  int robot_body = -1;
  int robot_mocap = -1;
  int cam_left = -1;
  int cam_right = -1;
  int laser_site = -1;
  Pose2D pose;

  std::vector<FeatureObject> features;
  std::vector<int> geom_class;  // per geom: feature index, kWall, kOther, kFloor, or kNone (robot)
  std::vector<LocalBox> geom_box;      // per geom: local bounding box
  std::vector<CrossSection> sections;  // at laser height, robot excluded
  std::vector<CrossSection>
      body_sections;  // at the heights the robot's body spans (clearance checks)
  std::vector<std::string> warnings;
  // The lights as loaded (ambient, diffuse, specular rgb per light; then the
  // headlight's), which SetLightScale scales; filled on the first call.
  std::vector<float> light_base;
  double light_scale = 1.0;

  Impl() = default;
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Renders camera `cam_id` into the off-screen buffer (segmentation colours
  // when `segment`).
  void Render(int cam_id, bool segment);
  // Fills geom_box, sections and body_sections (world_geometry.cc).
  void BuildGeometry();
  // The non-robot geoms' cross-sections with the plane z = height.
  std::vector<CrossSection> SectionsAt(double height) const;
};

}  // namespace salsa::sim
