// Writing a generated apartment as a scene folder (apartment_folder.h).
#include "harness/apartment_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <linux/fs.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/angles.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/io/content_hash.h"
#include "harness/output_dir.h"
#include "sim/apartment/image_pool.h"
#include "sim/errors.h"

namespace salsa::harness {
namespace {

namespace ap = sim::apartment;
namespace fs = std::filesystem;

// Six decimals: the same text whatever last-bit differences a libm gives.
double R(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;
}
nlohmann::ordered_json R3(const std::array<double, 3>& a) {
  return {R(a[0]), R(a[1]), R(a[2])};
}

}  // namespace

std::string ApartmentSet(std::uint64_t seed) {
  if (seed < 1000) return "train";
  if (seed < 1050) return "test";
  return "none";
}

namespace {

std::string Num(double v) {
  return fmt::format("{:.3f}", v);
}

std::string Scenario(const ap::Apartment& a, bool reverse, const std::string& scene_hash) {
  std::vector<sim::Waypoint> path = a.path;
  if (reverse) {
    // The same loop the other way: back through the waypoints before the start, then the start and
    // the nudge.
    const std::size_t loop_end =
        path.size() >= 2 ? path.size() - 2 : 0;  // index of the start (last before nudge)
    std::vector<sim::Waypoint> rev;
    for (std::size_t i = loop_end; i-- > 0;) rev.push_back(path[i]);
    for (std::size_t i = loop_end; i < path.size(); ++i) rev.push_back(path[i]);
    path = rev;
  }
  std::string y = fmt::format(
      "# A generated apartment's loop{} (salsa generate --seed {}): every room, back to the start, "
      "facing\n"
      "# the first features again so the loop can close. Thresholds as "
      "scenes/three_rooms/loop.yaml.\n",
      reverse ? ", driven the other way round" : "", a.options.seed);
  // The scene's own hash, so the scenario file (whose hash names a sweep's trials) changes with the
  // scene.
  y += "# scene.xml and assets/ content hash: " + scene_hash + "\n";
  y += "scene: scene.xml\nseed: 1\n";
  y += fmt::format("description: Generated apartment {} ({} rooms, {} x {} m), loop {} m{}.\n",
                   a.options.seed, a.layout.rooms.size(), Num(a.layout.width_m),
                   Num(a.layout.height_m), Num(a.path_length_m), reverse ? " reversed" : "");
  y += fmt::format("robot:\n  start: {{x_m: {}, y_m: {}, heading_deg: {}}}\npath:\n",
                   Num(a.start.x_m), Num(a.start.y_m), Num(geometry::RadToDeg(a.start.theta_rad)));
  for (const auto& w : path) y += fmt::format("  - [{}, {}]\n", Num(w.x_m), Num(w.y_m));
  y += "thresholds:\n"
       "  final_position_error_m: {max: 0.05}\n"
       "  final_heading_error_deg: {max: 1.0}\n"
       "  ate_rmse_m: {max: 0.10}\n"
       "  odometry_final_position_error_m: {min: 0.5}\n";
  return y;
}

nlohmann::ordered_json BoxJson(const ap::Box& b) {
  return {{"lo", R3(b.lo)}, {"hi", R3(b.hi)}};
}

nlohmann::ordered_json ImageJson(int index, const fs::path& root) {
  const ap::PoolImage& p = ap::ImagePool()[index];
  nlohmann::ordered_json j = {{"id", p.id}, {"kind", p.kind}, {"tags", p.tags}};
  j["source_file"] = p.Real() ? (root / p.file).string() : "";
  j["package"] = p.package;
  j["licence"] = p.licence;
  j["copyright"] = p.copyright;
  return j;
}

nlohmann::ordered_json GenerateJson(const ap::Apartment& a) {
  const auto& o = a.options;
  nlohmann::ordered_json j;
  j["generator"] = {{"name", "salsa generate"}, {"version", ap::kGeneratorVersion}};
  j["seed"] = o.seed;
  j["set"] = ApartmentSet(o.seed);
  nlohmann::ordered_json opts = {
      {"rooms", o.rooms}, {"width_m", R(o.width_m)}, {"height_m", R(o.height_m)}};
  // Every option's effective value, in GenerateOptionTable()'s order.
  opts["size_min_m"] = R(o.size_min_m), opts["size_max_m"] = R(o.size_max_m);
  opts["door_min_m"] = R(o.door_min_m), opts["door_max_m"] = R(o.door_max_m);
  opts["posters_min"] = o.posters_min, opts["posters_max"] = o.posters_max;
  opts["poster_z_min_m"] = R(o.poster_z_min_m), opts["poster_z_max_m"] = R(o.poster_z_max_m);
  opts["poster_w_min_m"] = R(o.poster_w_min_m), opts["poster_w_max_m"] = R(o.poster_w_max_m);
  opts["photo_share"] = R(o.photo_share), opts["clutter_density"] = R(o.clutter_density);
  opts["lights_min"] = o.lights_min, opts["lights_max"] = o.lights_max;
  opts["light_min"] = R(o.light_min), opts["light_max"] = R(o.light_max);
  opts["kelvin_min"] = R(o.kelvin_min), opts["kelvin_max"] = R(o.kelvin_max);
  opts["aliasing"] = o.aliasing;
  opts["path_min_m"] = R(o.path_min_m), opts["path_max_m"] = R(o.path_max_m);
  opts["max_attempts"] = o.max_attempts;
  opts["image_root"] = o.image_root;
  j["options"] = opts;
  j["draw"] = {
      {"attempt", a.attempt}, {"sub_seed", std::to_string(a.sub_seed)}, {"rejected", a.rejections}};
  j["size_m"] = {R(a.layout.width_m), R(a.layout.height_m)};
  auto& rooms = j["rooms"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < a.layout.rooms.size(); ++i) {
    const auto& r = a.layout.rooms[i];
    rooms.push_back(
        {{"name", r.name},
         {"role", a.room_roles[i]},
         {"cell", {R(r.cell.x0), R(r.cell.y0), R(r.cell.x1), R(r.cell.y1)}},
         {"interior", {R(r.interior.x0), R(r.interior.y0), R(r.interior.x1), R(r.interior.y1)}}});
  }
  auto& doors = j["doors"] = nlohmann::ordered_json::array();
  for (const auto& d : a.layout.doors) {
    doors.push_back({{"rooms", {d.room_a, d.room_b}},
                     {"wall", d.vertical ? "x" : "y"},
                     {"line_m", R(d.line)},
                     {"centre", {R(d.CentreX()), R(d.CentreY())}},
                     {"width_m", R(d.width)}});
  }
  nlohmann::ordered_json adjacent = nlohmann::ordered_json::array();
  for (const auto& [p, q] : a.layout.adjacency) adjacent.push_back({p, q});
  j["room_graph"] = {{"adjacent", adjacent}, {"cycle", a.cycle}, {"tour", a.tour}};
  auto& walls = j["walls"] = nlohmann::ordered_json::array();
  for (const auto& w : a.layout.walls)
    walls.push_back({{"name", w.name}, {"room", w.room}, {"box", BoxJson(w.box)}});
  auto& lights = j["lights"] = nlohmann::ordered_json::array();
  for (const auto& l : a.lights) {
    lights.push_back({{"dir", R3(l.dir)},
                      {"intensity", R(l.intensity)},
                      {"kelvin", R(l.kelvin)},
                      {"diffuse", R3(l.diffuse)}});
  }
  j["headlight"] = {{"ambient", R(a.head_ambient)}, {"diffuse", R(a.head_diffuse)}};
  j["bounce_light"] = R(a.bounce);
  const fs::path root = o.image_root;
  auto& objects = j["objects"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ap::Object& ob = a.objects[i];
    nlohmann::ordered_json x = {
        {"name", ob.name}, {"kind", ob.kind}, {"feature", ob.feature}, {"room", ob.room}};
    x["pos"] = ob.feature ? R3(ob.pos)
                          : R3({ob.bounds.Centre(0), ob.bounds.Centre(1), ob.bounds.Centre(2)});
    x["facing_deg"] =
        ob.facing[0] == 0 && ob.facing[1] == 0
            ? nlohmann::ordered_json(nullptr)
            : nlohmann::ordered_json(R(geometry::RadToDeg(std::atan2(ob.facing[1], ob.facing[0]))));
    x["size_m"] = R3({ob.bounds.hi[0] - ob.bounds.lo[0], ob.bounds.hi[1] - ob.bounds.lo[1],
                      ob.bounds.hi[2] - ob.bounds.lo[2]});
    x["bounds"] = BoxJson(ob.bounds);
    if (!ob.texture.empty()) x["texture"] = "assets/" + ob.texture + ".png";
    if (ob.image >= 0) {
      x["image"] = ImageJson(ob.image, root);
      x["print_m"] = {R(ob.width_m), R(ob.height_m)};
    }
    if (ob.kind == "fridge") {
      x["image"] = {{"id", "recipe/fridge_front"},
                    {"kind", "recipe"},
                    {"package", ""},
                    {"licence", "project"}};
      auto& mags = x["magnets"] = nlohmann::ordered_json::array();
      for (int m : ob.magnet_images) mags.push_back(ImageJson(m, root));
    }
    if (ob.feature) {
      const auto& v = a.visibility[i];
      x["visible_frames"] = v.frames;
      x["best_view"] = {R(v.best_view.x_m), R(v.best_view.y_m),
                        R(geometry::RadToDeg(v.best_view.theta_rad))};
    }
    objects.push_back(x);
  }
  auto& tex = j["textures"] = nlohmann::ordered_json::array();
  for (const auto& t : a.textures) {
    tex.push_back({{"file", "assets/" + t.name + ".png"},
                   {"source", t.source},
                   {"pixels", {t.size.width, t.size.height}}});
  }
  nlohmann::ordered_json way = nlohmann::ordered_json::array();
  for (const auto& w : a.path) way.push_back({R(w.x_m), R(w.y_m)});
  j["path"] = {
      {"start", {R(a.start.x_m), R(a.start.y_m), R(geometry::RadToDeg(a.start.theta_rad))}},
      {"waypoints", way},
      {"length_m", R(a.path_length_m)},
      {"camera_frames", a.camera_frames}};
  return j;
}

bool LooksGenerated(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / "generate.json", ec)) return true;
  return fs::is_directory(dir, ec) && fs::is_empty(dir, ec);
}

// Moves `stage` to `dir`: an atomic exchange when dir exists (then the old one is removed).
void SwapIn(const fs::path& stage, const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (syscall(SYS_renameat2, AT_FDCWD, stage.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) !=
        0) {
      throw EnvironmentError(
          fmt::format("{}: cannot replace the folder ({})", dir.string(), std::strerror(errno)));
    }
    fs::remove_all(stage, ec);
    return;
  }
  fs::rename(stage, dir, ec);
  if (ec)
    throw EnvironmentError(
        fmt::format("{}: cannot create the folder ({})", dir.string(), ec.message()));
}

}  // namespace

ap::GenerateOptions MakeGenerateOptions(std::uint64_t seed, int rooms, const std::string& size_m,
                                        const fs::path& image_root,
                                        const std::vector<Override>& sets) {
  ap::GenerateOptions o;
  o.seed = seed;
  o.rooms = rooms;
  if (!size_m.empty()) {
    double w = 0, h = 0;
    char x = 0;
    char tail = 0;
    if (std::sscanf(size_m.c_str(), "%lf%c%lf%c", &w, &x, &h, &tail) != 3 ||
        (x != 'x' && x != 'X')) {
      throw InputError(fmt::format("--size-m '{}': expected WxH in metres, e.g. 12x9.5", size_m));
    }
    o.width_m = w;
    o.height_m = h;
    if (!(w >= 6 && w <= 20 && h >= 6 && h <= 20)) {
      throw InputError(fmt::format("--size-m '{}': each side must be in [6, 20] m", size_m));
    }
  }
  if (!image_root.empty()) o.image_root = image_root;
  for (const Override& s : sets) ap::SetGenerateOption(&o, s.dotted_key, s.value);
  if (o.rooms < 2 || o.rooms > 6)
    throw InputError(fmt::format("--rooms must be in [2, 6], got {}", o.rooms));
  if (auto e = o.Validate()) throw InputError("--set " + *e);
  return o;
}

ap::Apartment GenerateApartment(const ap::GenerateOptions& o) {
  return ap::Generate(o);
}

void CheckApartmentOut(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(fmt::format("--out {}: is a file, not a folder", dir.string()));
  }
  if (fs::exists(dir, ec) && !LooksGenerated(dir)) {
    throw InputError(
        fmt::format("--out {}: the folder exists and was not written by salsa generate "
                    "(no generate.json); refusing to replace it",
                    dir.string()));
  }
}

void WriteApartmentFolder(const ap::Apartment& a, const fs::path& out_dir) {
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  CheckApartmentOut(dir);
  std::error_code ec;
  const fs::path stage =
      dir.parent_path() / fmt::format(".{}.tmp-{}", dir.filename().string(), getpid());
  fs::remove_all(stage, ec);
  try {
    fs::create_directories(dir.parent_path(), ec);
    const OutputDir out(stage);
    const std::string xml = ap::SceneXml(a);
    std::string hashed = xml;
    out.WriteText("scene.xml", xml);
    for (const auto& t : a.textures) {
      std::vector<uchar> png;
      if (!cv::imencode(".png", t.image, png))
        throw EnvironmentError(t.name + ": cannot encode the texture");
      const std::string_view bytes(reinterpret_cast<const char*>(png.data()), png.size());
      out.WriteText("assets/" + t.name + ".png", bytes);
      hashed += "\n" + t.name + "\n";
      hashed.append(bytes);
    }
    const std::string scene_hash = ContentHash(hashed);
    out.WriteText("loop.yaml", Scenario(a, false, scene_hash));
    out.WriteText("loop_reverse.yaml", Scenario(a, true, scene_hash));
    out.WriteJson("generate.json", GenerateJson(a));
    ThrowIfInterrupted();
    SwapIn(stage, dir);
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
}

bool ApartmentFolderMatches(const fs::path& dir, const ap::GenerateOptions& options) {
  std::ifstream in(dir / "generate.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    ap::Apartment probe;
    probe.options = options;
    // As plain (unordered) JSON, like the file read back: keys compare whatever their order.
    const auto want = nlohmann::json::parse(GenerateJson(probe).dump());
    return j.at("generator") == want.at("generator") && j.at("seed") == want.at("seed") &&
           j.at("options") == want.at("options");
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace salsa::harness
