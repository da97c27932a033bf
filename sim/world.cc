// World: loading the scene with the robot, names, features, pose.
#include "sim/world.h"

#include <algorithm>

#include <cassert>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/errors.h"
#include "sim/world_impl.h"
#include "sim/xml_escape.h"

namespace salsa::sim {
namespace {

constexpr const char* kWrapperName = "__salsa_world_with_robot__.xml";
constexpr const char* kFeaturePrefix = "feature_";

struct MujocoFatal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void ThrowMujocoError(const char* msg) {
  throw MujocoFatal(msg);
}

// Turns MuJoCo's mju_error (which would exit the process) into an exception
// for the scope of a call into MuJoCo. MuJoCo is built with unwind tables.
class ScopedMujocoErrorHandler {
 public:
  ScopedMujocoErrorHandler() : previous_(mju_user_error) { mju_user_error = ThrowMujocoError; }
  ~ScopedMujocoErrorHandler() { mju_user_error = previous_; }

 private:
  void (*previous_)(const char*);
};

bool StartsWith(const char* s, const char* prefix) {
  return s && std::string_view(s).starts_with(prefix);
}

// "floor" itself (not "floor_lamp"); planes count as floor whatever their name.
bool IsFloorName(const char* s) {
  return s && std::string_view(s) == "floor";
}

// MuJoCo's messages span lines; the CLI prints one.
std::string OneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (std::size_t i; (i = s.find('\n')) != std::string::npos;) s.replace(i, 1, "; ");
  return s;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  // +0 for a zero, so no "-0" appears in the file.
  return Num(v.x() + 0.0) + " " + Num(v.y() + 0.0) + " " + Num(v.z() + 0.0);
}

// A MuJoCo camera at `mount`: MuJoCo's camera x is OpenCV's, its y is OpenCV's -y
// (MuJoCo cameras look along their -z with y up).
std::string CameraXml(const char* name, const CameraMount& mount, const std::string& fovy) {
  return std::string("      <camera name=\"") + name + "\" pos=\"" + Vec(mount.position_robot_m) +
         "\" xyaxes=\"" + Vec(mount.R_robot_camera.col(0)) + " " +
         Vec(-mount.R_robot_camera.col(1)) + "\" fovy=\"" + fovy + "\"/>\n";
}

std::string RobotWrapper(const std::string& scene_file, const WorldOptions& o) {
  const StereoMount mount = StereoMountOf(o.camera);
  const std::string fovy = Num(o.camera.fovy_deg);
  std::ostringstream x;
  x << "<mujoco model=\"salsa_world\">\n"
    << "  <include file=\"" << XmlEscape(scene_file) << "\"/>\n"
    << "  <worldbody>\n"
    << "    <body name=\"robot\" mocap=\"true\" pos=\"0 0 0\">\n"
    // Group 3 is not rendered (mjvOption default) and rays exclude this body.
    << "      <geom name=\"robot_base\" type=\"cylinder\" size=\"0.15 0.05\" pos=\"0 0 0.05\""
       " group=\"3\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.2 0.2 1\"/>\n"
    << "      <site name=\"robot_laser\" pos=\"0 0 " << Num(o.laser.height_m)
    << "\" size=\"0.01\" group=\"3\"/>\n"
    << CameraXml("robot_camera_left", mount.left, fovy)
    << CameraXml("robot_camera_right", mount.right, fovy) << "    </body>\n"
    << "  </worldbody>\n"
    << "</mujoco>\n";
  return x.str();
}

mjModel* LoadWithRobot(const std::filesystem::path& scene, const WorldOptions& options,
                       std::vector<std::string>* warnings) {
  const std::string xml = RobotWrapper(scene.filename().string(), options);
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kWrapperName, static_cast<int>(xml.size())) != 0) {
    throw EnvironmentError("could not create the MuJoCo virtual wrapper file");
  }
  const int index = mj_findFileVFS(vfs.get(), kWrapperName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  const std::string wrapper_path = (scene.parent_path() / kWrapperName).string();
  char error[1000] = "";
  mjModel* m = nullptr;
  try {
    ScopedMujocoErrorHandler guard;
    m = mj_loadXML(wrapper_path.c_str(), vfs.get(), error, sizeof error);
  } catch (const MujocoFatal& e) {
    mj_deleteVFS(vfs.get());
    throw InputError(scene.string() + ": MuJoCo: " + OneLine(e.what()));
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(scene.string() + ": MuJoCo could not load the scene: " + OneLine(error));
  if (error[0] != '\0') warnings->push_back(scene.string() + ": MuJoCo warning: " + OneLine(error));
  return m;
}

}  // namespace

World::Impl::~Impl() {
  if ((context_made || scene_made) && egl) {
    try {
      egl->MakeCurrent();
    } catch (...) {
    }
  }
  if (context_made) mjr_freeContext(&con);
  if (scene_made) mjv_freeScene(&scn);
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
}

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

World World::Load(const std::filesystem::path& scene_xml, const WorldOptions& options) {
  if (auto e = options.Validate()) throw InputError(*e);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene_xml, ec)) {
    throw InputError(scene_xml.string() + ": scene file not found");
  }
  const std::filesystem::path scene = std::filesystem::absolute(scene_xml);
  std::vector<std::string> warnings;
  // The model first, so bad input fails before EGL is touched.
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(LoadWithRobot(scene, options, &warnings),
                                                     mj_deleteModel);
  auto impl = std::make_unique<Impl>();
  if (options.render) impl->egl.emplace();  // the EGL context (may throw EnvironmentError)
  mjModel* m = impl->m = model.release();
  impl->warnings = std::move(warnings);
  impl->options = options;
  impl->scene_path = scene;
  impl->robot_body = mj_name2id(m, mjOBJ_BODY, "robot");
  impl->cam_left = mj_name2id(m, mjOBJ_CAMERA, "robot_camera_left");
  impl->cam_right = mj_name2id(m, mjOBJ_CAMERA, "robot_camera_right");
  impl->laser_site = mj_name2id(m, mjOBJ_SITE, "robot_laser");
  assert(impl->robot_body > 0 && impl->cam_left >= 0 && impl->cam_right >= 0 &&
         impl->laser_site >= 0);
  impl->robot_mocap = m->body_mocapid[impl->robot_body];
  assert(impl->robot_mocap >= 0);

  // Names beginning with "robot" are reserved for the robot (DESIGN.md, contract 2).
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (b != impl->robot_body && StartsWith(name, "robot")) {
      throw InputError(scene.string() + ": body '" + name + "' uses the reserved prefix 'robot'");
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (m->geom_bodyid[g] != impl->robot_body && StartsWith(name, "robot")) {
      throw InputError(scene.string() + ": geom '" + name + "' uses the reserved prefix 'robot'");
    }
  }

  // mjrContext's texture arrays hold 100 (although mjMAXTEXTURE says 1000); more overruns memory.
  constexpr int kMaxTextures = sizeof(mjrContext::texture) / sizeof(mjrContext::texture[0]);
  if (m->ntex > kMaxTextures) {
    throw InputError(scene.string() + ": " + std::to_string(m->ntex) +
                     " textures, MuJoCo 2.2.2 renders at most " + std::to_string(kMaxTextures));
  }
  // Rendering: exact resolution, no multisampling (speed, determinism).
  m->vis.global.offwidth = options.camera.width_px;
  m->vis.global.offheight = options.camera.height_px;
  m->vis.quality.offsamples = 0;
  impl->d = mj_makeData(m);
  mjv_defaultOption(&impl->opt);
  impl->opt.flags[mjVIS_RANGEFINDER] = 0;
  mjv_defaultScene(&impl->scn);
  mjr_defaultContext(&impl->con);
  if (options.render) try {
      ScopedMujocoErrorHandler guard;
      mjv_makeScene(m, &impl->scn, std::max(1000, 2 * m->ngeom + 100));
      impl->scene_made = true;
      mjr_makeContext(m, &impl->con, mjFONTSCALE_100);
      impl->context_made = true;
      mjr_setBuffer(mjFB_OFFSCREEN, &impl->con);
    } catch (const MujocoFatal& e) {
      throw EnvironmentError(std::string("MuJoCo rendering context: ") + e.what());
    }
  if (options.render && (impl->con.offWidth != options.camera.width_px ||
                         impl->con.offHeight != options.camera.height_px)) {
    throw EnvironmentError("off-screen buffer is " + std::to_string(impl->con.offWidth) + "x" +
                           std::to_string(impl->con.offHeight) + ", wanted " +
                           std::to_string(options.camera.width_px) + "x" +
                           std::to_string(options.camera.height_px));
  }
  impl->scn.flags[mjRND_SHADOW] = options.camera.shadows ? 1 : 0;
  impl->scn.flags[mjRND_REFLECTION] = options.camera.reflections ? 1 : 0;

  mj_kinematics(m, impl->d);
  mj_camlight(m, impl->d);

  // Features and the object-id class of every geom.
  std::vector<int> body_feature(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!StartsWith(name, kFeaturePrefix)) continue;
    FeatureObject f;
    f.body_name = name;
    f.name = f.body_name.substr(std::string_view(kFeaturePrefix).size());
    f.body_id = b;
    f.position_world =
        Eigen::Vector3d(impl->d->xpos[3 * b], impl->d->xpos[3 * b + 1], impl->d->xpos[3 * b + 2]);
    body_feature[b] = static_cast<int>(impl->features.size());
    impl->features.push_back(f);
  }
  if (impl->features.empty())
    impl->warnings.push_back(scene.string() + ": scene has no feature_ body");
  impl->geom_class.assign(m->ngeom, kOther);
  std::vector<int> feature_geoms(impl->features.size(), 0);
  for (int g = 0; g < m->ngeom; ++g) {
    int& cls = impl->geom_class[g];
    if (m->geom_bodyid[g] == impl->robot_body) {
      cls = kNone;
      continue;
    }
    bool wall = StartsWith(mj_id2name(m, mjOBJ_GEOM, g), "wall");
    bool floor = m->geom_type[g] == mjGEOM_PLANE || IsFloorName(mj_id2name(m, mjOBJ_GEOM, g));
    int feature = -1;
    for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b]) {
      if (body_feature[b] >= 0 && feature < 0) feature = body_feature[b];
      wall = wall || StartsWith(mj_id2name(m, mjOBJ_BODY, b), "wall");
      floor = floor || IsFloorName(mj_id2name(m, mjOBJ_BODY, b));
    }
    if (feature >= 0) {
      cls = feature;
      ++feature_geoms[feature];
    } else if (wall) {
      cls = kWall;
    } else if (floor) {
      cls = kFloor;
    }
  }
  for (std::size_t i = 0; i < impl->features.size(); ++i) {
    if (feature_geoms[i] == 0) {
      impl->warnings.push_back(scene.string() + ": body '" + impl->features[i].body_name +
                               "' has no geom");
    }
  }
  impl->BuildGeometry();
  World world(std::move(impl));
  world.SetRobotPose(Pose2D{});
  return world;
}

void World::SetRobotPose(const Pose2D& pose) {
  Impl& w = *impl_;
  w.pose = pose;
  double* pos = w.d->mocap_pos + 3 * w.robot_mocap;
  double* quat = w.d->mocap_quat + 4 * w.robot_mocap;
  pos[0] = pose.x_m;
  pos[1] = pose.y_m;
  pos[2] = 0.0;
  quat[0] = std::cos(0.5 * pose.theta_rad);
  quat[1] = 0.0;
  quat[2] = 0.0;
  quat[3] = std::sin(0.5 * pose.theta_rad);
  mj_kinematics(w.m, w.d);
  mj_camlight(w.m, w.d);
}

Pose2D World::robot_pose() const {
  return impl_->pose;
}
const std::vector<FeatureObject>& World::features() const {
  return impl_->features;
}

Eigen::Matrix3d World::BodyRotationWorld(int body_id) const {
  if (body_id < 0 || body_id >= impl_->m->nbody) {
    throw std::out_of_range("World::BodyRotationWorld: body id " + std::to_string(body_id) +
                            " not in [0, " + std::to_string(impl_->m->nbody) + ")");
  }
  const mjtNum* x = impl_->d->xmat + 9 * body_id;  // row-major 3x3
  Eigen::Matrix3d r;
  r << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  return r;
}
CameraIntrinsics World::intrinsics() const {
  return impl_->options.camera.Intrinsics();
}
StereoMount World::camera_mount() const {
  return StereoMountOf(impl_->options.camera);
}
const WorldOptions& World::options() const {
  return impl_->options;
}
const RendererInfo& World::renderer() const {
  static const RendererInfo kNone{"none", "", "", "", "", "", ""};
  return impl_->egl ? impl_->egl->info() : kNone;
}
const std::vector<std::string>& World::warnings() const {
  return impl_->warnings;
}

std::string World::GeomName(int geom_id) const {
  const char* n = mj_id2name(impl_->m, mjOBJ_GEOM, geom_id);
  return n ? n : "";
}

std::string World::BodyName(int body_id) const {
  const char* n = mj_id2name(impl_->m, mjOBJ_BODY, body_id);
  return n ? n : "";
}

std::string World::GeomRootBodyName(int geom_id) const {
  const mjModel* m = impl_->m;
  if (geom_id < 0 || geom_id >= m->ngeom)
    throw std::out_of_range("World::GeomRootBodyName: no geom " + std::to_string(geom_id));
  int body = m->geom_bodyid[geom_id];
  while (body > 0 && m->body_parentid[body] > 0) body = m->body_parentid[body];
  return body == 0 ? "world" : BodyName(body);
}

int World::GeomClass(int geom_id) const {
  return impl_->geom_class.at(geom_id);
}

bool World::HasFloor() const {
  return std::find(impl_->geom_class.begin(), impl_->geom_class.end(), kFloor) !=
         impl_->geom_class.end();
}

}  // namespace salsa::sim
