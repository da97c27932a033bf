// `salsa render SCENARIO --at x,y,heading_deg`: one stereo frame, one scan and
// the truth grid at a given pose, with every ground-truth picture.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/geometry/angles.h"
#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/io/ros_map_writer.h"
#include "harness/output_dir.h"
#include "harness/path_check.h"
#include "harness/provenance.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "harness/truth_images.h"
#include "harness/world_loader.h"
#include "sim/world.h"

namespace salsa::harness {
namespace {

sim::Pose2D ParseAt(const std::string& at) {
  std::stringstream ss(at);
  std::vector<double> v;
  for (std::string part; std::getline(ss, part, ',');) {
    try {
      std::size_t used = 0;
      const double d = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(d)) throw std::invalid_argument(part);
      v.push_back(d);
    } catch (const std::exception&) {
      throw InputError(
          fmt::format("--at '{}': '{}' is not a number (expected x,y,heading_deg)", at, part));
    }
  }
  if (v.size() != 3) throw InputError(fmt::format("--at '{}': expected x,y,heading_deg", at));
  if (std::abs(v[2]) > 360.0) {
    throw InputError(
        fmt::format("--at '{}': heading_deg must be in [-360, 360], got {}", at, v[2]));
  }
  return {v[0], v[1], geometry::DegToRad(v[2])};
}

}  // namespace

int RunRender(const RenderArgs& args) {
  const sim::Pose2D pose = ParseAt(args.at);
  const Scenario sc = LoadScenario(args.common.scenario, args.common.overrides);
  sim::World world = LoadWorld(sc);
  ValidatePoseInWorld(sc, world, pose, "--at");
  world.SetRobotPose(pose);
  const sim::StereoFrame frame = world.RenderStereo();
  sim::GaussianStream noise(SeedsFor(sc.seed).laser_range);
  const sim::LaserScan scan = world.CastLaser(noise);
  const sim::TruthGrid grid = world.RasterizeTruthGrid(sc.grid.cell_m);

  const OutputDir out(
      args.common.out_dir.empty() ? DefaultOutDir(sc.file, "render") : args.common.out_dir,
      {{sc.file, sc.scene_path},
       {"left.png", "right.png", "depth.png", "depth_preview.png", "mask.png", "mask_ids.json",
        "scan.png", "truth_grid.pgm", "truth_grid.yaml", "render.json"}});
  out.WriteImage("left.png", frame.left_bgr);
  out.WriteImage("right.png", frame.right_bgr);
  out.WriteImage("depth.png", DepthMillimetres(frame.depth_m));
  out.WriteImage("depth_preview.png", DepthPreview(frame.depth_m));
  out.WriteImage("mask.png", ColourMask(frame.object_ids));
  out.WriteJson("mask_ids.json", MaskLegend(frame.object_ids, world.features()));
  out.WriteImage("scan.png", DrawScanOverGrid(grid, scan));
  out.WriteText("truth_grid.pgm", FormatRosPgm(TruthGridImage(grid)));
  out.WriteText("truth_grid.yaml", FormatRosMapYaml("truth_grid.pgm", {grid.cell_m, grid.origin_x_m,
                                                                       grid.origin_y_m}));

  nlohmann::ordered_json visible = nlohmann::ordered_json::array();
  for (const auto& v : frame.visible) {
    visible.push_back({{"object", world.features()[v.feature_index].body_name},
                       {"pixel_area", v.pixel_area},
                       {"in_image_fraction", v.in_image_fraction},
                       {"depth_m", v.depth_m}});
  }
  const auto K = world.intrinsics();
  out.WriteJson("render.json",
                {{"scenario", sc.name},
                 {"robot_pose",
                  {{"x_m", pose.x_m},
                   {"y_m", pose.y_m},
                   {"heading_deg", geometry::RadToDeg(pose.theta_rad)}}},
                 {"intrinsics", {{"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy}}},
                 {"baseline_m", sc.camera.baseline_m},
                 {"visible_objects", visible},
                 {"provenance", ProvenanceJson(sc, world.renderer())}});
  std::printf("salsa render: wrote %s (%zu feature objects visible)\n", out.path().c_str(),
              frame.visible.size());
  return kExitPassed;
}

}  // namespace salsa::harness
