// `salsa record SCENARIO`: drives the whole path and writes the sensor stream
// with its ground truth as a dataset folder (README "Datasets"). index.json is
// written last: a folder without it is incomplete.
#include <fmt/format.h>

#include <cstdio>
#include <string>

#include "core/geometry/angles.h"
#include "harness/commands.h"
#include "harness/dataset_format.h"
#include "harness/errors.h"
#include "harness/fault_injector.h"
#include "harness/interrupt.h"
#include "harness/io/number_format.h"
#include "harness/io/read_file.h"
#include "harness/io/ros_map_writer.h"
#include "harness/io/tum_writer.h"
#include "harness/output_dir.h"
#include "harness/progress.h"
#include "harness/provenance.h"
#include "harness/record_frame.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "harness/truth_images.h"
#include "harness/world_loader.h"

namespace salsa::harness {
namespace {

// Every number in its shortest exact form: a replay reads back what was handed on.
std::string Num(double v) {
  return std::isfinite(v) ? FormatNumberExact(v) : "nan";
}

std::string RangesRow(int scan, const Tick& t, const std::vector<double>& ranges) {
  std::string row = fmt::format("{},{},{}", scan, t.index, Num(t.t_s));
  for (double r : ranges) row += "," + Num(r);
  return row + "\n";
}

std::string OdometryRow(const Tick& t, const sim::OdometryReading& u) {
  return fmt::format("{},{},{},{}\n", Num(t.t_s), Num(u.drot1_rad), Num(u.dtrans_m),
                     Num(u.drot2_rad));
}

std::string Vec(const Eigen::Vector3d& v) {
  return fmt::format("({}, {}, {})", Num(v.x()), Num(v.y()), Num(v.z()));
}

// index.json's camera.mounting, from the mount the simulator rendered with.
std::string DescribeMount(const sim::StereoMount& m) {
  const auto& R = m.left.R_robot_camera;
  return fmt::format(
      "robot frame x forward, y left, z up, metres: left camera at {}, right camera at {}; "
      "both with optical axis {}, image x {}, image y {}; rectified",
      Vec(m.left.position_robot_m), Vec(m.right.position_robot_m), Vec(R.col(2)), Vec(R.col(0)),
      Vec(R.col(1)));
}

std::vector<std::string> OverrideStrings(const std::vector<Override>& overrides) {
  std::vector<std::string> out;
  for (const auto& o : overrides) out.push_back(o.dotted_key + "=" + o.value);
  return out;
}

std::string ReadScenarioText(const std::filesystem::path& file) {
  std::optional<std::string> text = ReadFileBytes(file);
  if (!text) throw EnvironmentError(file.string() + ": cannot read the scenario file");
  return std::move(*text);
}

}  // namespace

cv::Mat ObjectIdsPng(const cv::Mat& ids) {
  cv::Mat out;
  ids.convertTo(out, CV_16U, 1.0, 16.0);
  return out;
}

void WriteRecordFrame(const OutputDir& out, int frame_index, const sim::StereoFrame& f) {
  const std::string id = fmt::format("{:06d}", frame_index);
  out.WriteImage("left/" + id + ".png", f.left_bgr);
  out.WriteImage("right/" + id + ".png", f.right_bgr);
  out.WriteImage("depth/" + id + ".png", DepthMillimetres(f.depth_m));
  out.WriteImage("object_ids/" + id + ".png", ObjectIdsPng(f.object_ids));
}

int RunRecord(const CommonArgs& args) {
  const Scenario sc = LoadScenario(args.scenario, args.overrides);
  sim::World world = LoadScoredWorld(sc);
  SensorLoop loop(sc);
  FaultInjector faults(sc);  // the recording holds what the faulty sensors handed on
  // left/, right/, depth/ and object_ids/ hold the frames (recorded in the manifest).
  const OutputDir out(
      args.out_dir.empty() ? DefaultOutDir(sc.file, "record") : args.out_dir,
      {{sc.file, sc.scene_path},
       {"frames.csv", "scans.csv", "scans_truth.csv", "odometry.csv", "odometry_truth.csv",
        "truth_poses.tum", "truth_grid.pgm", "truth_grid.yaml", "objects.csv", "ticks.csv",
        "visible.csv", "objects_moved.csv", "scenario.yaml", "index.json"}});
  const std::vector<sim::FeatureObject> objects_at_start = world.features();

  std::string frames = "frame,tick,t_s,left,right,depth,object_ids,x_m,y_m,theta_rad\n";
  const std::string beams_header = [&] {
    std::string h = "scan,tick,t_s";
    for (int i = 0; i < sc.laser.beams; ++i) h += fmt::format(",r{}", i);
    return h + "\n";
  }();
  std::string scans = beams_header, scans_truth = beams_header;
  std::string odometry = "t_s,drot1_rad,dtrans_m,drot2_rad\n";
  std::string odometry_truth = odometry;
  std::vector<TimedPose> truth_track;
  std::string ticks = std::string(kTicksHeader) + "\n";
  std::string visible = std::string(kVisibleHeader) + "\n";
  std::string moved = std::string(kObjectsMovedHeader) + "\n";

  Progress progress("record: frame", loop.total_camera_frames());
  int n_scans = 0;
  Tick t;
  while (loop.Next(&t)) {
    ThrowIfInterrupted();
    world.SetRobotPose(t.truth_pose);
    const std::size_t moves = faults.moves().size();
    faults.BeforeSensing(world, t);
    for (std::size_t m = moves; m < faults.moves().size(); ++m) {
      for (std::size_t i = 0; i < world.features().size(); ++i) {
        const auto& f = world.features()[i];
        if (f.body_name != faults.moves()[m].body_name) continue;
        moved += fmt::format("{},{},{},{},{}\n", t.index, i, Num(f.position_world.x()),
                             Num(f.position_world.y()), Num(f.position_world.z()));
      }
    }
    ticks += TicksRow(t);
    truth_track.push_back({t.t_s, {t.truth_pose.x_m, t.truth_pose.y_m, t.truth_pose.theta_rad}});
    if (t.index > 0) {
      odometry += OdometryRow(t, t.odometry);
      odometry_truth += OdometryRow(t, t.truth_increment);
    }
    if (t.laser) {
      if (const auto scan = faults.Laser(t, world.CastLaser(loop.laser_noise()))) {
        scans += RangesRow(n_scans, t, scan->ranges_m);
        scans_truth += RangesRow(n_scans, t, scan->truth_ranges_m);
        ++n_scans;
      }
    }
    if (t.camera) {
      const auto handed_on = faults.Camera(t, [&] { return world.RenderStereo(); });
      progress.Update(t.camera_frame + 1, fmt::format("t {:.1f} s", t.t_s));
      if (!handed_on) continue;  // camera_dropout: no frame at this tick
      const sim::StereoFrame& f = *handed_on;
      WriteRecordFrame(out, t.camera_frame, f);
      visible += VisibleRows(t.camera_frame, f.visible);
      const std::string id = fmt::format("{:06d}", t.camera_frame);
      frames +=
          fmt::format("{},{},{},left/{}.png,right/{}.png,depth/{}.png,object_ids/{}.png,{},{},{}\n",
                      t.camera_frame, t.index, Num(t.t_s), id, id, id, id, Num(t.truth_pose.x_m),
                      Num(t.truth_pose.y_m), Num(t.truth_pose.theta_rad));
    }
  }
  progress.Finish();

  ThrowIfInterrupted();
  const sim::TruthGrid grid = world.RasterizeTruthGrid(sc.grid.cell_m);
  out.WriteText("frames.csv", frames);
  out.WriteText("scans.csv", scans);
  out.WriteText("scans_truth.csv", scans_truth);
  out.WriteText("odometry.csv", odometry);
  out.WriteText("odometry_truth.csv", odometry_truth);
  out.WriteText("truth_poses.tum", FormatTumTrajectory(truth_track));
  out.WriteText("truth_grid.pgm", FormatRosPgm(TruthGridImage(grid)));
  out.WriteText("truth_grid.yaml", FormatRosMapYaml("truth_grid.pgm", {grid.cell_m, grid.origin_x_m,
                                                                       grid.origin_y_m}));
  out.WriteText("ticks.csv", ticks);
  out.WriteText("visible.csv", visible);
  out.WriteText("objects_moved.csv", moved);
  out.WriteText("scenario.yaml", ReadScenarioText(sc.file));
  std::string objects = "index,name,x_m,y_m,z_m\n";
  for (std::size_t i = 0; i < objects_at_start.size(); ++i) {
    const auto& f = objects_at_start[i];
    objects += fmt::format("{},{},{},{},{}\n", i, f.body_name, Num(f.position_world.x()),
                           Num(f.position_world.y()), Num(f.position_world.z()));
  }
  out.WriteText("objects.csv", objects);

  const auto K = world.intrinsics();
  nlohmann::ordered_json index = {
      {"format", kDatasetFormat},
      {"scenario", sc.name},
      {"scenario_file", sc.file.string()},
      {"overrides", OverrideStrings(args.overrides)},
      {"scene", sc.scene_path.filename().string()},
      {"seed", sc.seed},
      {"tick_hz", sc.drive.tick_hz},
      {"frames", loop.total_camera_frames()},
      {"scans", n_scans},
      {"ticks", loop.total_ticks()},
      {"path_length_m", loop.path_length_m()},
      {"camera",
       {{"width_px", sc.camera.width_px},
        {"height_px", sc.camera.height_px},
        {"fx", K.fx},
        {"fy", K.fy},
        {"cx", K.cx},
        {"cy", K.cy},
        {"baseline_m", world.camera_mount().baseline_m()},
        {"height_m", sc.camera.height_m},
        {"rate_hz", sc.camera.rate_hz},
        {"mounting", DescribeMount(world.camera_mount())}}},
      {"laser",
       {{"beams", sc.laser.beams},
        {"fov_deg", sc.laser.fov_deg},
        {"angle_min_rad", sc.laser.AngleMinRad()},
        {"angle_increment_rad", sc.laser.AngleIncrementRad()},
        {"max_range_m", sc.laser.max_range_m},
        {"range_noise_m", sc.laser.range_noise_m},
        {"height_m", sc.laser.height_m},
        {"rate_hz", sc.laser.rate_hz}}},
      {"truth_grid",
       {{"cell_m", grid.cell_m},
        {"origin_x_m", grid.origin_x_m},
        {"origin_y_m", grid.origin_y_m},
        {"width", grid.width},
        {"height", grid.height},
        {"min_x_m", grid.min_x_m},
        {"min_y_m", grid.min_y_m},
        {"max_x_m", grid.max_x_m},
        {"max_y_m", grid.max_y_m}}},
      {"faults", FaultCountsJson(faults.counts(loop))},
      {"moves", MovesJson(faults.moves())},
      {"files",
       {{"frames.csv", "one row per stereo frame: image paths and the exact robot pose"},
        {"left/, right/", "rectified stereo pair, 8-bit BGR PNG"},
        {"depth/", "left camera z-depth, 16-bit PNG, millimetres, 0 = none"},
        {"object_ids/",
         "left object-id mask, 16-bit PNG, value = id + 16: id >= 0 indexes objects.csv, "
         "-1 none, -2 wall, -3 other, -4 floor"},
        {"scans.csv", "one row per scan: noisy ranges in metres per beam, nan = no return"},
        {"scans_truth.csv", "the same beams, exact ranges"},
        {"odometry.csv", "noisy odometry increment per tick (Thrun's rot1, trans, rot2)"},
        {"odometry_truth.csv", "the exact increments"},
        {"truth_poses.tum", "exact robot pose per tick, TUM format (t x y z qx qy qz qw)"},
        {"truth_grid.pgm, truth_grid.yaml", "truth occupancy grid at laser height, ROS map_server"},
        {"objects.csv", "the scene's feature_ bodies and their world positions at the start"},
        {"objects_moved.csv", "an object_moved fault's new position, from the tick it acts at"},
        {"ticks.csv",
         "one row per drive tick: exact pose and increment, odometry reading, which sensors "
         "fire, the camera frame, kidnap"},
        {"visible.csv",
         "per frame the feature objects in the left image: pixel area, bounding box, fraction "
         "inside the image, depth"},
        {"scenario.yaml", "the scenario file as given (index.json overrides were applied to it)"}}},
      {"provenance", ProvenanceJson(sc, world.renderer())}};
  ThrowIfInterrupted();  // index.json last: a folder without it is incomplete
  out.WriteJson("index.json", index);
  std::printf("salsa record: wrote %d frames and %d scans to %s\n", loop.total_camera_frames(),
              n_scans, out.path().c_str());
  return kExitPassed;
}

}  // namespace salsa::harness
