#include "sim/apartment/features.h"

#include "assets/recipe/textures.h"
#include "sim/apartment/image_pool.h"

namespace salsa::sim::apartment {
namespace {

// A feature object on the wall frame `f` at u along it, its centre `d` into
// the room at height z, facing the room (x along the wall, y up), textured
// with tex_<name>.
Object WallFeature(Placer& p, const char* kind, int room, const WallFrame& f, double u, double d,
                   double z, const Box& bounds) {
  Object o;
  o.name = "feature_" + p.Name(kind);
  o.kind = kind;
  o.feature = true;
  o.room = room;
  const auto c = f.At(u, d);
  o.pos = {c[0], c[1], z};
  o.facing = f.n;
  o.xaxis = {-f.n[1], f.n[0], 0};
  o.yaxis = {0, 0, 1};
  o.bounds = bounds;
  o.texture = "tex_" + o.name;
  return o;
}

}  // namespace

bool Poster(Placer& p, int room, int image, double w, double h, double zc, double p_corner) {
  Apartment& a = p.apt();
  for (int tries = 0; tries < 30; ++tries) {
    const WallSpan* span = nullptr;
    double u = 0;
    if (!p.WallSlot(room, w, p_corner, &span, &u)) return false;
    const WallFrame f(*span);
    const Box b = f.Region(u - w / 2, u + w / 2, 0.0, 0.014, zc - h / 2, zc + h / 2);
    if (!p.Free(b)) continue;
    Object o = WallFeature(p, "poster", room, f, u, 0.008, zc, b);
    o.image = image;
    o.width_m = w;
    o.height_m = h;
    o.geoms.push_back({"box", {0, 0, 0}, {w / 2, h / 2, 0.006}, "mat_" + o.name, ""});
    a.textures.push_back({o.texture, ImagePool()[image].id, recipe::ImageSize(w, h), {}});
    a.materials.push_back(Material::Textured("mat_" + o.name, o.texture, 1, false));
    p.Add(std::move(o));
    return true;
  }
  return false;
}

bool Fridge(Placer& p, int room, const std::vector<int>& magnets) {
  Apartment& a = p.apt();
  for (int tries = 0; tries < 30; ++tries) {
    const WallSpan* span = nullptr;
    double u = 0;
    if (!p.WallSlot(room, 0.72, 0.5, &span, &u)) return false;
    const WallFrame f(*span);
    const Box b = f.Region(u - 0.36, u + 0.36, 0.0, 0.77, 0.0, 1.8);
    if (!p.Free(b)) continue;
    Object o = WallFeature(p, "fridge", room, f, u, 0.728, 0.9, b);
    o.width_m = 0.69;
    o.height_m = 1.79;
    o.magnet_images = magnets;
    o.geoms = {{"box", {0, 0, -0.358}, {0.35, 0.9, 0.35}, "mat_white_appliance", ""},
               {"box", {0, 0, -0.004}, {0.345, 0.895, 0.004}, "mat_" + o.name, ""},
               {"box", {-0.29, 0.496, 0.025}, {0.012, 0.12, 0.012}, "mat_steel", ""},
               {"box", {-0.29, 0.025, 0.025}, {0.012, 0.21, 0.012}, "mat_steel", ""}};
    a.textures.push_back({o.texture, "recipe/fridge_front", {198, 512}, {}});
    a.materials.push_back(Material::Textured("mat_" + o.name, o.texture, 1, false));
    p.Add(std::move(o));
    return true;
  }
  return false;
}

// A table against a wall with a row of books standing on it, spines out.
bool Books(Placer& p, int room) {
  Rng& rng = p.rng();
  for (int tries = 0; tries < 30; ++tries) {
    const double tw = rng.Uniform(1.0, 1.5), td = 0.6, top = rng.Chance(0.5) ? 0.74 : 0.9;
    const WallSpan* span = nullptr;
    double u = 0;
    if (!p.WallSlot(room, tw, 0.3, &span, &u)) return false;
    const WallFrame f(*span);
    const Box all = f.Region(u - tw / 2, u + tw / 2, 0.0, td, 0.0, top + 0.32);
    if (!p.Free(all)) continue;
    Object t;
    t.name = p.Name(top > 0.8 ? "shelf" : "book_table");
    t.kind = "book_table";
    t.room = room;
    t.facing = f.n;
    t.geoms.push_back(
        BoxGeom(f.Region(u - tw / 2, u + tw / 2, 0.0, td, top - 0.04, top), "mat_wood"));
    if (top > 0.8) {  // a low cabinet-style shelf: solid sides and back
      t.geoms.push_back(BoxGeom(f.Region(u - tw / 2, u + tw / 2, 0.0, td - 0.02, 0.0, top - 0.04),
                                "mat_wood_dark"));
    } else {
      for (double su : {-1.0, 1.0})
        for (double sd : {0.05, td - 0.05})
          t.geoms.push_back(
              BoxGeom(f.Region(u + su * (tw / 2 - 0.05) - 0.025, u + su * (tw / 2 - 0.05) + 0.025,
                               sd - 0.025, sd + 0.025, 0.0, top - 0.04),
                      "mat_wood_dark"));
    }
    // The row of books: spines at d = td - 0.08, standing on the top.
    const int n = rng.Int(10, 14);
    std::vector<double> thick(n), height(n), depth(n);
    double row = 0, hmax = 0;
    for (int i = 0; i < n; ++i) {
      thick[i] = rng.Uniform(0.028, 0.06);
      height[i] = rng.Uniform(0.2, 0.3);
      depth[i] = rng.Uniform(0.15, 0.22);
      row += thick[i] + 0.002;
      hmax = std::max(hmax, height[i]);
    }
    if (row > tw - 0.1) continue;
    Object b;
    b.name = "feature_" + p.Name("books");
    b.kind = "books";
    b.feature = true;
    b.room = room;
    const double spine_d = td - 0.08;
    const auto c = f.At(u, spine_d);
    b.pos = {c[0], c[1], top + hmax / 2};
    b.facing = f.n;
    b.xaxis = {f.n[0], f.n[1], 0};
    b.yaxis = {-f.n[1], f.n[0], 0};
    b.width_m = row;
    b.height_m = hmax;
    double y = -row / 2;
    for (int i = 0; i < n; ++i) {
      const auto col = RandomHsv(rng, 0, 360, 0.3, 0.9, 0.15, 0.9);
      const double yc = y + thick[i] / 2, zc = height[i] / 2 - hmax / 2;
      b.geoms.push_back({"box",
                         {-depth[i] / 2, yc, zc},
                         {depth[i] / 2, thick[i] / 2, height[i] / 2},
                         "mat_book",
                         Rgb(col[0], col[1], col[2])});
      const std::string ink = rng.Chance(0.5) ? Rgb(0.95, 0.85, 0.45) : Rgb(0.1, 0.1, 0.1);
      b.geoms.push_back({"box",
                         {0.0008, yc, zc + height[i] * 0.3},
                         {0.0015, thick[i] * 0.4, 0.012},
                         "mat_book",
                         ink});
      b.geoms.push_back({"box",
                         {0.0008, yc, zc - height[i] * 0.08},
                         {0.0015, thick[i] * 0.33, height[i] * 0.18},
                         "mat_book",
                         ink});
      y += thick[i] + 0.002;
    }
    b.bounds = f.Region(u - row / 2, u + row / 2, spine_d - 0.22, spine_d + 0.002, top, top + hmax);
    p.Add(std::move(t));
    p.Add(std::move(b));
    return true;
  }
  return false;
}

}  // namespace salsa::sim::apartment
