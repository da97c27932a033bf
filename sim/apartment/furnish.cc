#include "sim/apartment/furnish.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "assets/recipe/textures.h"
#include "sim/apartment/clutter.h"
#include "sim/apartment/features.h"
#include "sim/apartment/image_pool.h"
#include "sim/apartment/placer.h"

namespace salsa::sim::apartment {
namespace {

std::array<double, 3> KelvinRgb(double k) {
  const double t = k / 100.0;
  double r = t <= 66 ? 255 : 329.698727446 * std::pow(t - 60, -0.1332047592);
  double g = t <= 66 ? 99.4708025861 * std::log(t) - 161.1195681661
                     : 288.1221695283 * std::pow(t - 60, -0.0755148492);
  double b = t >= 66 ? 255 : (t <= 19 ? 0 : 138.5177312231 * std::log(t - 10) - 305.0447927307);
  auto c = [](double v) { return std::clamp(v, 0.0, 255.0) / 255.0; };
  const double m = std::max({c(r), c(g), c(b)});
  return {c(r) / m, c(g) / m, c(b) / m};
}

void Materials(Rng& rng, Apartment* a) {
  auto& m = a->materials;
  for (std::size_t r = 0; r < a->layout.rooms.size(); ++r) {
    const auto c = RandomHsv(rng, 0, 360, 0.03, 0.28, 0.68, 0.92);
    m.push_back(Material::Colour("mat_wall_" + std::to_string(r), c[0], c[1], c[2]));
  }
  const auto outer = RandomHsv(rng, 0, 360, 0.0, 0.1, 0.65, 0.85);
  m.push_back(Material::Colour("mat_wall_outer", outer[0], outer[1], outer[2]));
  const double cv = rng.Uniform(0.86, 0.97);
  m.push_back(Material::Colour("mat_ceiling", cv, cv, cv * rng.Uniform(0.96, 1.0)));
  if (rng.Chance(0.6)) {
    a->textures.push_back({"floor_wood", "recipe/floor_wood", {512, 512}, {}});
    m.push_back(Material::Textured("mat_floor", "floor_wood", 0.5, true));
  } else {
    const auto f = RandomHsv(rng, 0, 60, 0.1, 0.4, 0.35, 0.7);
    m.push_back(Material::Colour("mat_floor", f[0], f[1], f[2]));
  }
  auto plain = [&](const char* name, double r, double g, double b) {
    m.push_back(Material::Colour(name, r, g, b));
  };
  const auto wood = RandomHsv(rng, 20, 38, 0.4, 0.65, 0.35, 0.75);
  m.push_back(Material::Colour("mat_wood", wood[0], wood[1], wood[2]));
  plain("mat_wood_dark", wood[0] * 0.6, wood[1] * 0.6, wood[2] * 0.6);
  const auto fabric = RandomHsv(rng, 0, 360, 0.2, 0.6, 0.3, 0.7);
  m.push_back(Material::Colour("mat_fabric", fabric[0], fabric[1], fabric[2]));
  plain("mat_white_appliance", 0.90, 0.91, 0.92);
  plain("mat_steel", 0.62, 0.64, 0.66);
  plain("mat_black", 0.07, 0.07, 0.08);
  plain("mat_pot", 0.70, 0.38, 0.25);
  plain("mat_leaf", 0.20, 0.45, 0.18);
  plain("mat_cabinet", 0.92, 0.90, 0.84);
  plain("mat_book", 1, 1, 1);
  m.push_back(Material::Colour("mat_window", 0.97, 0.98, 1.0, 0.85));
}

void Lights(Rng& rng, Apartment* a) {
  const auto& o = a->options;
  const int n = rng.Int(o.lights_min, o.lights_max);
  for (int i = 0; i < n; ++i) {
    Light l;
    const double az = rng.Uniform(0, 2 * std::numbers::pi), tilt = rng.Uniform(0.2, 0.9);
    l.pos = {rng.Uniform(0, a->layout.width_m), rng.Uniform(0, a->layout.height_m), 2.4};
    l.dir = {std::cos(az) * tilt, std::sin(az) * tilt, -1};
    l.intensity = rng.Uniform(o.light_min, o.light_max);
    l.kelvin = rng.Uniform(o.kelvin_min, o.kelvin_max);
    const auto c = KelvinRgb(l.kelvin);
    l.diffuse = {l.intensity * c[0], l.intensity * c[1], l.intensity * c[2]};
    a->lights.push_back(l);
  }
  a->head_ambient = rng.Uniform(0.30, 0.45);
  a->head_diffuse = rng.Uniform(0.24, 0.38);
  a->bounce = rng.Uniform(0.2, 0.34);
}

std::vector<int> Draw(Rng& rng, std::vector<int> from, int n) {
  std::vector<int> out;
  for (int i = 0; i < n && !from.empty(); ++i) {
    const int k = rng.Int(0, static_cast<int>(from.size()) - 1);
    out.push_back(from[k]);
    from.erase(from.begin() + k);
  }
  return out;
}

}  // namespace

std::vector<Box> DoorKeepOuts(const Layout& l) {
  std::vector<Box> out;
  for (const Door& d : l.doors) {
    const double a0 = d.centre - d.width / 2 - 0.3, a1 = d.centre + d.width / 2 + 0.3;
    if (d.vertical)
      out.push_back(Box{{d.line - 1.0, a0, 0}, {d.line + 1.0, a1, kWallHeightM}});
    else
      out.push_back(Box{{a0, d.line - 1.0, 0}, {a1, d.line + 1.0, kWallHeightM}});
  }
  return out;
}

bool Furnish(Rng& rng, Apartment* a, std::string* why) {
  const GenerateOptions& o = a->options;
  const int k = static_cast<int>(a->layout.rooms.size());
  // Roles: the kitchen holds the fridge, the study the books (the living room when there are two
  // rooms).
  std::vector<std::string> roles = {"living", "kitchen", "study", "bedroom", "office", "hall"};
  std::vector<int> order(k);
  for (int i = 0; i < k; ++i) order[i] = i;
  for (int i = k; i > 1; --i) std::swap(order[i - 1], order[rng.Int(0, i - 1)]);
  a->room_roles.assign(k, "");
  for (int i = 0; i < k; ++i) a->room_roles[order[i]] = roles[i];
  const int kitchen = order[1], study = k >= 3 ? order[2] : order[0], living = order[0];

  Materials(rng, a);
  Lights(rng, a);
  Placer p(rng, a);

  // Images: photographs for photo_share of the posters, drawn images for the rest.
  std::vector<int> real, drawn;
  for (int i = 0; i < static_cast<int>(ImagePool().size()); ++i)
    (ImagePool()[i].Real() ? real : drawn).push_back(i);
  const int n_posters = rng.Int(o.posters_min, o.posters_max);
  const int n_photo = static_cast<int>(std::lround(n_posters * o.photo_share));
  std::vector<int> images = Draw(rng, real, n_photo);
  for (int i : Draw(rng, drawn, n_posters - n_photo)) images.push_back(i);
  for (int i = static_cast<int>(images.size()); i > 1; --i)
    std::swap(images[i - 1], images[rng.Int(0, i - 1)]);

  // Feature furniture first (it needs the most room), then posters, then clutter.
  if (!Fridge(p, kitchen, Draw(rng, o.photo_share > 0 ? real : drawn, 2))) {
    *why = "no wall space for the fridge";
    return false;
  }
  if (!Books(p, study)) {
    *why = "no wall space for the books";
    return false;
  }
  const double d = o.clutter_density;
  auto some = [&](double base) {
    return static_cast<int>(std::lround(base * d * rng.Uniform(0.6, 1.4)));
  };
  // Big clutter before the posters so walls fill realistically.
  for (int i = 0, n = some(1.0); i < n; ++i) Sofa(p, living);
  for (int i = 0, n = some(1.0); i < n; ++i) Tv(p, living);
  for (int i = 0, n = some(1.5); i < n; ++i) Cabinet(p, kitchen);
  for (int r = 0; r < k; ++r) {
    if (a->room_roles[r] == "bedroom" || a->room_roles[r] == "study") {
      for (int i = 0, n = some(1.0); i < n; ++i) Wardrobe(p, r);
    }
    if (a->room_roles[r] == "office" || a->room_roles[r] == "hall") {
      for (int i = 0, n = some(1.0); i < n; ++i) Cabinet(p, r);
    }
  }

  int placed = 0, first_room = -1;
  std::vector<int> room_cycle(k);
  for (int i = 0; i < k; ++i) room_cycle[i] = i;
  for (int i = k; i > 1; --i) std::swap(room_cycle[i - 1], room_cycle[rng.Int(0, i - 1)]);
  double alias_w = 0, alias_h = 0;
  for (int i = 0; i < n_posters; ++i) {
    int room = room_cycle[i % k];
    int image = images[i];
    double w = rng.Uniform(o.poster_w_min_m, o.poster_w_max_m);
    static const double aspects[] = {0.67, 0.75, 1.0, 1.33, 1.5};
    // Recipe designs keep their own aspect; other images are cropped to a drawn one.
    const PoolImage& pi = ImagePool()[image];
    const double aspect =
        pi.kind == "recipe" ? recipe::DesignAspect(pi.id.substr(7)) : aspects[rng.Int(0, 4)];
    double h = w / aspect;
    const double hc = std::clamp(h, 0.25, 1.3);
    if (pi.kind != "recipe" && w / hc >= 0.6 && w / hc <= 1.6) h = hc;
    double zc = rng.Uniform(o.poster_z_min_m, o.poster_z_max_m);
    if (o.aliasing && placed == 1) {  // the second poster repeats the first in another room
      image = a->objects.back().image;
      w = alias_w;
      h = alias_h;
      if (room == first_room) room = room_cycle[(i + 1) % k];
    }
    zc = std::clamp(zc, h / 2 + 0.1, kWallHeightM - h / 2 - 0.1);
    if (Poster(p, room, image, w, h, zc, 0.25)) {
      if (placed == 0) first_room = room, alias_w = w, alias_h = h;
      ++placed;
    } else if (o.aliasing && placed == 1) {
      *why = "no room for the aliased poster";
      return false;
    }
  }
  if (placed < o.posters_min) {
    *why = "placed " + std::to_string(placed) +
           " posters, fewer than posters_min = " + std::to_string(o.posters_min);
    return false;
  }

  for (int i = 0, n = some(1.0); i < n; ++i) DiningTable(p, kitchen);
  for (int i = 0, n = some(1.0); i < n; ++i) CoffeeTable(p, living);
  for (int r = 0; r < k; ++r) {
    for (int i = 0, n = some(0.7); i < n; ++i) Plant(p, r);
  }
  int variant = 0;
  for (int i = 0, n = some(1.0); i < n; ++i) WallpaperPanel(p, rng.Int(0, k - 1), variant++);
  for (int i = 0, n = some(1.0); i < n; ++i) FloorTiles(p, rng.Int(0, k - 1), variant++);
  for (int i = 0, n = some(1.5); i < n; ++i) Window(p, rng.Int(0, k - 1));
  for (int i = 0, n = some(2.5); i < n; ++i) Panel(p, rng.Int(0, k - 1));
  return true;
}

}  // namespace salsa::sim::apartment
