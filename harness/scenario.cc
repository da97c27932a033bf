#include "harness/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/geometry/angles.h"
#include "core/options_message.h"
#include "harness/errors.h"
#include "harness/metrics/metric_names.h"
#include "harness/scenario_sections.h"
#include "harness/yaml_binder.h"
#include "harness/yaml_checks.h"

namespace salsa::harness {
namespace {

void BindRobot(YamlSection& s, RobotSpec* robot) {
  s.Section("start", [&](YamlSection& st) {
    double heading_deg = geometry::RadToDeg(robot->start.theta_rad);
    st.Field("x_m", &robot->start.x_m);
    st.Field("y_m", &robot->start.y_m);
    st.Field("heading_deg", &heading_deg);
    if (std::abs(heading_deg) > 360.0) {
      st.Fail(st.Key("heading_deg"),
              core::WithValue("must be in [-360, 360] degrees", heading_deg));
    }
    robot->start.theta_rad = geometry::DegToRad(heading_deg);
  });
  s.Field("radius_m", &robot->radius_m);
  if (!(robot->radius_m > 0.0 && robot->radius_m <= 2.0))
    s.Fail(s.Key("radius_m"), "must be in (0, 2] m");
}

double Number(const YamlSection& s, const YAML::Node& n, const std::string& key) {
  try {
    if (n.IsScalar() && !IsQuotedScalar(n)) {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    }
  } catch (const YAML::Exception&) {
  }
  s.Fail(key, "must be a finite number, got " + Describe(n));
}

void BindPath(YamlSection& s, std::vector<sim::Waypoint>* path) {
  s.Custom("path", [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence()) s.Fail(key, "must be a list of [x_m, y_m] waypoints, got " + Describe(n));
    path->clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string wk = key + "[" + std::to_string(i) + "]";
      const YAML::Node w = n[i];
      if (!w.IsSequence() || w.size() != 2) s.Fail(wk, "must be [x_m, y_m], got " + Describe(w));
      path->push_back({Number(s, w[0], wk + "[0]"), Number(s, w[1], wk + "[1]")});
    }
  });
  if (path->empty()) s.Fail("path", "must list at least one waypoint");
}

void BindThresholds(YamlSection& s, std::vector<Threshold>* out) {
  s.Custom("thresholds", [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsMap())
      s.Fail(key, "must map metric names to {max: v} or {min: v}, got " + Describe(n));
    for (const auto& kv : n) {
      const std::string metric = Printable(kv.first.Scalar());
      const std::string mk = key + "." + metric;
      if (!IsKnownMetric(metric) && !IsTimingMetric(metric)) {
        s.Fail(mk, "unknown metric (see `salsa run --help` for the metric names)");
      }
      // A timing metric's bare key (real_time_factor) is checked as timing.<key>.
      Threshold t{ThresholdMetricName(metric), std::nullopt, std::nullopt};
      YamlSection b(kv.second, mk, s.file());
      if (!kv.second.IsMap())
        s.Fail(mk, "must be {max: v} or {min: v}, got " + Describe(kv.second));
      double v = 0;
      if (b.Has("min")) {
        b.Field("min", &v);
        t.min = v;
      }
      if (b.Has("max")) {
        b.Field("max", &v);
        t.max = v;
      }
      b.Finish();
      if (auto err = t.Validate()) s.Fail(mk, *err);
      out->push_back(t);
    }
  });
}

template <typename Options>
void CheckValid(const std::filesystem::path& file, const Options& o) {
  if (auto err = o.Validate()) FailValidation(file, "", *err);
}

Scenario Bind(const YAML::Node& root, const std::filesystem::path& file) {
  Scenario sc;
  sc.file = file;
  sc.name = file.stem().string();
  YamlSection top(root, "", file);
  std::string scene;
  top.Field("scene", &scene);
  if (scene.empty())
    top.Fail("scene", "is required (the scene file, relative to the scenario file)");
  sc.scene_path = (file.parent_path() / scene).lexically_normal();
  top.Field("description", &sc.description);
  top.Field("seed", &sc.seed);
  if (!top.Has("robot")) top.Fail("robot", "is required (robot.start: {x_m, y_m, heading_deg})");
  top.Section("robot", [&](YamlSection& s) {
    if (!s.Has("start")) s.Fail("robot.start", "is required ({x_m, y_m, heading_deg})");
    BindRobot(s, &sc.robot);
  });
  if (!top.Has("path")) top.Fail("path", "is required (a list of [x_m, y_m] waypoints)");
  BindPath(top, &sc.path);
  top.Section("camera", [&](YamlSection& s) { BindCamera(s, &sc.camera); });
  top.Section("laser", [&](YamlSection& s) { BindLaser(s, &sc.laser); });
  top.Section("odometry", [&](YamlSection& s) { BindOdometry(s, &sc.odometry); });
  top.Section("drive", [&](YamlSection& s) { BindDrive(s, &sc.drive); });
  top.Section("detector", [&](YamlSection& s) { BindDetector(s, &sc.detector); });
  top.Section("stereo", [&](YamlSection& s) { BindStereo(s, &sc.stereo); });
  top.Section("slam", [&](YamlSection& s) { BindSlam(s, &sc.slam); });
  top.Section("grid", [&](YamlSection& s) { BindGrid(s, &sc.grid); });
  top.Section("oracle", [&](YamlSection& s) {
    s.Field("known_association", &sc.oracle.known_association);
    s.Field("perfect_odometry", &sc.oracle.perfect_odometry);
  });
  BindFaults(top, &sc.faults);
  BindThresholds(top, &sc.thresholds);
  top.Finish();

  CheckValid(file, sc.camera);
  CheckValid(file, sc.laser);
  CheckValid(file, sc.odometry);
  CheckValid(file, sc.drive);
  if (auto err = sim::ValidateSensorRates(sc.drive, sc.camera.rate_hz, sc.laser.rate_hz)) {
    FailValidation(file, "", *err);
  }
  if (auto err = sc.detector.Validate()) FailValidation(file, "detector", *err);
  if (auto err = sc.stereo.Validate()) FailValidation(file, "stereo", *err);
  if (auto err = sc.slam.Validate()) FailValidation(file, "slam", *err);
  if (auto err = sc.grid.Validate()) FailValidation(file, "grid", *err);
  return sc;
}

Scenario ParseNode(YAML::Node root, const std::filesystem::path& file,
                   const std::vector<Override>& overrides) {
  if (!root.IsDefined() || root.IsNull()) throw InputError(file.string() + ": the file is empty");
  if (!root.IsMap()) throw InputError(file.string() + ": must be a mapping of keys to values");
  try {
    ApplyOverrides(root, overrides);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  return Bind(root, file);
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::filesystem::path& file,
                       const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  CheckYamlKeys(root, file);
  return ParseNode(root, file, overrides);
}

Scenario LoadScenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file.string() + ": no such scenario file");
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseScenario(ss.str(), file, overrides);
}

}  // namespace salsa::harness
