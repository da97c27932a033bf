#include "sim/apartment/furnish.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "assets/recipe/textures.h"
#include "sim/apartment/image_pool.h"

namespace salsa::sim::apartment {
namespace {

constexpr double kGap = 0.03;  // between placed objects

// A room side seen from inside: along-wall coordinate u, distance from the wall face d.
struct WallFrame {
  Side side;
  double face;
  std::array<double, 2> n;  // into the room
  WallFrame(const WallSpan& s) : side(s.side), face(s.line) {
    switch (side) {
      case Side::kSouth: n = {0, 1}; break;
      case Side::kNorth: n = {0, -1}; break;
      case Side::kWest: n = {1, 0}; break;
      case Side::kEast: n = {-1, 0}; break;
    }
  }
  bool AlongX() const { return side == Side::kSouth || side == Side::kNorth; }
  std::array<double, 2> At(double u, double d) const {
    return AlongX() ? std::array<double, 2>{u, face + n[1] * d} : std::array<double, 2>{face + n[0] * d, u};
  }
  Box Region(double u0, double u1, double d0, double d1, double z0, double z1) const {
    const auto a = At(u0, d0), b = At(u1, d1);
    return Box{{std::min(a[0], b[0]), std::min(a[1], b[1]), z0}, {std::max(a[0], b[0]), std::max(a[1], b[1]), z1}};
  }
};

Geom BoxGeom(const Box& b, const std::string& material, const std::string& rgba = "") {
  return {"box", {b.Centre(0), b.Centre(1), b.Centre(2)}, {b.Half(0), b.Half(1), b.Half(2)}, material, rgba};
}

Box BoundsOf(const std::vector<Geom>& geoms) {
  Box u = Box::FromCentre(geoms[0].pos[0], geoms[0].pos[1], geoms[0].pos[2], 0, 0, 0);
  for (const Geom& g : geoms) {
    double hx = g.size[0], hy = g.size[1], hz = g.size[2];
    if (g.type == "cylinder") hx = hy = g.size[0], hz = g.size[1];
    if (g.type == "sphere") hx = hy = hz = g.size[0];
    u = u.Union(Box::FromCentre(g.pos[0], g.pos[1], g.pos[2], hx, hy, hz));
  }
  return u;
}

std::string Rgb(double r, double g, double b) {
  char s[64];
  std::snprintf(s, sizeof s, "%.3f %.3f %.3f 1", r, g, b);
  return s;
}

std::array<double, 3> HsvToRgb(double h, double s, double v) {
  const double c = v * s, hp = std::fmod(h, 360.0) / 60.0, x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  const double m = v - c;
  return {r + m, g + m, b + m};
}

// Tanner Helland's fit of a black body's colour, normalised to its brightest channel.
std::array<double, 3> KelvinRgb(double k) {
  const double t = k / 100.0;
  double r = t <= 66 ? 255 : 329.698727446 * std::pow(t - 60, -0.1332047592);
  double g = t <= 66 ? 99.4708025861 * std::log(t) - 161.1195681661 : 288.1221695283 * std::pow(t - 60, -0.0755148492);
  double b = t >= 66 ? 255 : (t <= 19 ? 0 : 138.5177312231 * std::log(t - 10) - 305.0447927307);
  auto c = [](double v) { return std::clamp(v, 0.0, 255.0) / 255.0; };
  const double m = std::max({c(r), c(g), c(b)});
  return {c(r) / m, c(g) / m, c(b) / m};
}

class Placer {
 public:
  Placer(Rng& rng, Apartment* a) : rng_(rng), a_(*a), spans_(WallSpans(a->layout)), blocked_(DoorKeepOuts(a->layout)) {}

  bool Free(const Box& b) const {
    for (const Box& k : blocked_) {
      if (b.Overlaps(k, kGap)) return false;
    }
    for (const Object& o : a_.objects) {
      if (b.Overlaps(o.bounds, kGap)) return false;
    }
    const Rect& in = RoomInterior(b);
    return b.lo[0] >= in.x0 - 1e-9 && b.hi[0] <= in.x1 + 1e-9 && b.lo[1] >= in.y0 - 1e-9 && b.hi[1] <= in.y1 + 1e-9;
  }

  const Rect& RoomInterior(const Box& b) const {
    static const Rect none{1e9, 1e9, -1e9, -1e9};
    const int r = RoomAt(a_.layout, b.Centre(0), b.Centre(1));
    return r < 0 ? none : a_.layout.rooms[r].interior;
  }

  // Spans of a room (or any room, room < 0) at least `width` long.
  std::vector<const WallSpan*> Spans(int room, double width) const {
    std::vector<const WallSpan*> out;
    for (const WallSpan& s : spans_) {
      if ((room < 0 || s.room == room) && s.hi - s.lo >= width) out.push_back(&s);
    }
    return out;
  }

  // A wall slot of `width` on one of the room's spans; near a corner with probability p_corner.
  bool WallSlot(int room, double width, double p_corner, const WallSpan** span, double* u) {
    const auto spans = Spans(room, width + 0.02);
    if (spans.empty()) return false;
    *span = spans[rng_.Int(0, static_cast<int>(spans.size()) - 1)];
    const double lo = (*span)->lo + width / 2 + 0.01, hi = (*span)->hi - width / 2 - 0.01;
    if (rng_.Chance(p_corner)) {
      *u = rng_.Chance(0.5) ? lo + rng_.Uniform(0.0, std::min(0.3, hi - lo)) : hi - rng_.Uniform(0.0, std::min(0.3, hi - lo));
    } else {
      *u = rng_.Uniform(lo, hi);
    }
    return true;
  }

  Object& Add(Object o) {
    o.bounds = o.feature ? o.bounds : BoundsOf(o.geoms);
    a_.objects.push_back(std::move(o));
    return a_.objects.back();
  }

  std::string Name(const std::string& kind) { return kind + "_" + std::to_string(count_[kind]++); }

  Rng& rng() { return rng_; }
  Apartment& apt() { return a_; }

  // A wall-mounted box object of plain geoms (sofa, cabinet, ...). `build` fills geoms in wall-frame boxes.
  template <typename Build>
  bool PlaceOnWall(int room, const std::string& kind, double width, double depth, double height, Build build,
                   double p_corner = 0.3) {
    for (int tries = 0; tries < 25; ++tries) {
      const WallSpan* span = nullptr;
      double u = 0;
      if (!WallSlot(room, width, p_corner, &span, &u)) return false;
      const WallFrame f(*span);
      const Box whole = f.Region(u - width / 2, u + width / 2, 0.0, depth, 0.0, height);
      if (!Free(whole)) continue;
      Object o;
      o.name = Name(kind);
      o.kind = kind;
      o.room = room;
      o.facing = f.n;
      build(f, u, &o);
      Add(std::move(o));
      return true;
    }
    return false;
  }

  // A free-standing object with footprint w x d (world x, y) somewhere in the room.
  template <typename Build>
  bool PlaceInRoom(int room, const std::string& kind, double w, double d, double height, Build build) {
    const Rect& in = a_.layout.rooms[room].interior;
    for (int tries = 0; tries < 25; ++tries) {
      const bool turn = rng_.Chance(0.5);
      const double fw = turn ? d : w, fd = turn ? w : d;
      if (in.Width() < fw + 0.6 || in.Height() < fd + 0.6) continue;
      const double cx = rng_.Uniform(in.x0 + fw / 2 + 0.3, in.x1 - fw / 2 - 0.3);
      const double cy = rng_.Uniform(in.y0 + fd / 2 + 0.3, in.y1 - fd / 2 - 0.3);
      const Box whole = Box::FromCentre(cx, cy, height / 2, fw / 2, fd / 2, height / 2);
      if (!Free(whole)) continue;
      Object o;
      o.name = Name(kind);
      o.kind = kind;
      o.room = room;
      build(whole, turn, &o);
      Add(std::move(o));
      return true;
    }
    return false;
  }

 private:
  Rng& rng_;
  Apartment& a_;
  std::vector<WallSpan> spans_;
  std::vector<Box> blocked_;
  std::map<std::string, int> count_;
};

void Materials(Rng& rng, Apartment* a) {
  auto& m = a->materials;
  for (std::size_t r = 0; r < a->layout.rooms.size(); ++r) {
    const auto c = HsvToRgb(rng.Uniform(0, 360), rng.Uniform(0.03, 0.28), rng.Uniform(0.68, 0.92));
    m.push_back({"mat_wall_" + std::to_string(r), {c[0], c[1], c[2], 1}});
  }
  const auto outer = HsvToRgb(rng.Uniform(0, 360), rng.Uniform(0.0, 0.1), rng.Uniform(0.65, 0.85));
  m.push_back({"mat_wall_outer", {outer[0], outer[1], outer[2], 1}});
  const double cv = rng.Uniform(0.86, 0.97);
  m.push_back({"mat_ceiling", {cv, cv, cv * rng.Uniform(0.96, 1.0), 1}});
  if (rng.Chance(0.6)) {
    a->textures.push_back({"floor_wood", "recipe/floor_wood", {512, 512}, {}});
    m.push_back({"mat_floor", {1, 1, 1, 1}, "floor_wood", 0.5, true});
  } else {
    const auto f = HsvToRgb(rng.Uniform(0, 60), rng.Uniform(0.1, 0.4), rng.Uniform(0.35, 0.7));
    m.push_back({"mat_floor", {f[0], f[1], f[2], 1}});
  }
  auto plain = [&](const char* name, double r, double g, double b) { m.push_back({name, {r, g, b, 1}}); };
  const auto wood = HsvToRgb(rng.Uniform(20, 38), rng.Uniform(0.4, 0.65), rng.Uniform(0.35, 0.75));
  m.push_back({"mat_wood", {wood[0], wood[1], wood[2], 1}});
  plain("mat_wood_dark", wood[0] * 0.6, wood[1] * 0.6, wood[2] * 0.6);
  const auto fabric = HsvToRgb(rng.Uniform(0, 360), rng.Uniform(0.2, 0.6), rng.Uniform(0.3, 0.7));
  m.push_back({"mat_fabric", {fabric[0], fabric[1], fabric[2], 1}});
  plain("mat_white_appliance", 0.90, 0.91, 0.92);
  plain("mat_steel", 0.62, 0.64, 0.66);
  plain("mat_black", 0.07, 0.07, 0.08);
  plain("mat_pot", 0.70, 0.38, 0.25);
  plain("mat_leaf", 0.20, 0.45, 0.18);
  plain("mat_cabinet", 0.92, 0.90, 0.84);
  plain("mat_book", 1, 1, 1);
  m.push_back({"mat_window", {0.97, 0.98, 1.0, 1}, "", 1, false, 0.85});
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

// ------------------------------------------------------------------ features

bool Poster(Placer& p, int room, int image, double w, double h, double zc, double p_corner) {
  Apartment& a = p.apt();
  for (int tries = 0; tries < 30; ++tries) {
    const WallSpan* span = nullptr;
    double u = 0;
    if (!p.WallSlot(room, w, p_corner, &span, &u)) return false;
    const WallFrame f(*span);
    const Box b = f.Region(u - w / 2, u + w / 2, 0.0, 0.014, zc - h / 2, zc + h / 2);
    if (!p.Free(b)) continue;
    Object o;
    o.name = "feature_" + p.Name("poster");
    o.kind = "poster";
    o.feature = true;
    o.room = room;
    const auto c = f.At(u, 0.008);
    o.pos = {c[0], c[1], zc};
    o.facing = f.n;
    o.xaxis = {-f.n[1], f.n[0], 0};
    o.yaxis = {0, 0, 1};
    o.bounds = b;
    o.image = image;
    o.width_m = w;
    o.height_m = h;
    o.texture = "tex_" + o.name;
    o.geoms.push_back({"box", {0, 0, 0}, {w / 2, h / 2, 0.006}, "mat_" + o.name});
    a.textures.push_back({o.texture, ImagePool()[image].id, recipe::ImageSize(w, h), {}});
    a.materials.push_back({"mat_" + o.name, {1, 1, 1, 1}, o.texture, 1, false});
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
    Object o;
    o.name = "feature_" + p.Name("fridge");
    o.kind = "fridge";
    o.feature = true;
    o.room = room;
    const auto c = f.At(u, 0.728);
    o.pos = {c[0], c[1], 0.9};
    o.facing = f.n;
    o.xaxis = {-f.n[1], f.n[0], 0};
    o.yaxis = {0, 0, 1};
    o.bounds = b;
    o.width_m = 0.69;
    o.height_m = 1.79;
    o.magnet_images = magnets;
    o.texture = "tex_" + o.name;
    o.geoms = {{"box", {0, 0, -0.358}, {0.35, 0.9, 0.35}, "mat_white_appliance"},
               {"box", {0, 0, -0.004}, {0.345, 0.895, 0.004}, "mat_" + o.name},
               {"box", {-0.29, 0.496, 0.025}, {0.012, 0.12, 0.012}, "mat_steel"},
               {"box", {-0.29, 0.025, 0.025}, {0.012, 0.21, 0.012}, "mat_steel"}};
    a.textures.push_back({o.texture, "recipe/fridge_front", {198, 512}, {}});
    a.materials.push_back({"mat_" + o.name, {1, 1, 1, 1}, o.texture, 1, false});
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
    const Box table = f.Region(u - tw / 2, u + tw / 2, 0.0, td, 0.0, top);
    const Box all = f.Region(u - tw / 2, u + tw / 2, 0.0, td, 0.0, top + 0.32);
    if (!p.Free(all)) continue;
    Object t;
    t.name = p.Name(top > 0.8 ? "shelf" : "book_table");
    t.kind = "book_table";
    t.room = room;
    t.facing = f.n;
    t.geoms.push_back(BoxGeom(f.Region(u - tw / 2, u + tw / 2, 0.0, td, top - 0.04, top), "mat_wood"));
    if (top > 0.8) {  // a low cabinet-style shelf: solid sides and back
      t.geoms.push_back(BoxGeom(f.Region(u - tw / 2, u + tw / 2, 0.0, td - 0.02, 0.0, top - 0.04), "mat_wood_dark"));
    } else {
      for (double su : {-1.0, 1.0})
        for (double sd : {0.05, td - 0.05})
          t.geoms.push_back(BoxGeom(f.Region(u + su * (tw / 2 - 0.05) - 0.025, u + su * (tw / 2 - 0.05) + 0.025,
                                             sd - 0.025, sd + 0.025, 0.0, top - 0.04),
                                    "mat_wood_dark"));
    }
    (void)table;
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
      const auto col = HsvToRgb(rng.Uniform(0, 360), rng.Uniform(0.3, 0.9), rng.Uniform(0.15, 0.9));
      const double yc = y + thick[i] / 2, zc = height[i] / 2 - hmax / 2;
      b.geoms.push_back({"box", {-depth[i] / 2, yc, zc}, {depth[i] / 2, thick[i] / 2, height[i] / 2}, "mat_book",
                         Rgb(col[0], col[1], col[2])});
      const std::string ink = rng.Chance(0.5) ? Rgb(0.95, 0.85, 0.45) : Rgb(0.1, 0.1, 0.1);
      b.geoms.push_back({"box", {0.0008, yc, zc + height[i] * 0.3}, {0.0015, thick[i] * 0.4, 0.012}, "mat_book", ink});
      b.geoms.push_back({"box", {0.0008, yc, zc - height[i] * 0.08}, {0.0015, thick[i] * 0.33, height[i] * 0.18},
                         "mat_book", ink});
      y += thick[i] + 0.002;
    }
    b.bounds = f.Region(u - row / 2, u + row / 2, spine_d - 0.22, spine_d + 0.002, top, top + hmax);
    p.Add(std::move(t));
    p.Add(std::move(b));
    return true;
  }
  return false;
}

// ------------------------------------------------------------------ clutter

bool Sofa(Placer& p, int room) {
  const double w = p.rng().Uniform(1.6, 2.2);
  return p.PlaceOnWall(room, "sofa", w, 0.85, 0.85, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.85, 0.1, 0.45), "mat_fabric"));
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.22, 0.45, 0.85), "mat_fabric"));
    for (double s : {-1.0, 1.0})
      o->geoms.push_back(BoxGeom(f.Region(u + s * w / 2 - (s > 0 ? 0.18 : 0), u + s * w / 2 + (s < 0 ? 0.18 : 0),
                                          0.22, 0.85, 0.45, 0.62), "mat_fabric"));
    for (double s : {-1.0, 1.0})
      for (double d : {0.05, 0.8})
        o->geoms.push_back(BoxGeom(f.Region(u + s * (w / 2 - 0.06) - 0.03, u + s * (w / 2 - 0.06) + 0.03, d - 0.03,
                                            d + 0.03, 0.0, 0.1), "mat_wood_dark"));
  });
}

bool Cabinet(Placer& p, int room) {
  const double w = p.rng().Uniform(0.8, 1.6), h = p.rng().Uniform(0.8, 1.0);
  return p.PlaceOnWall(room, "cabinet", w, 0.45, h, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.43, 0.0, h - 0.03), "mat_cabinet"));
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.45, h - 0.03, h), "mat_wood"));
  });
}

bool Wardrobe(Placer& p, int room) {
  const double w = p.rng().Uniform(1.0, 1.6);
  return p.PlaceOnWall(room, "wardrobe", w, 0.6, 2.0, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.6, 0.0, 2.0), "mat_wood"));
    o->geoms.push_back(BoxGeom(f.Region(u - 0.01, u + 0.01, 0.6, 0.605, 0.05, 1.95), "mat_wood_dark"));
  });
}

bool Tv(Placer& p, int room) {
  const double w = p.rng().Uniform(1.2, 1.6), sw = p.rng().Uniform(0.9, 1.15), sh = p.rng().Uniform(0.55, 0.68);
  return p.PlaceOnWall(room, "tv", w, 0.4, 0.55 + sh + 0.05, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.4, 0.0, 0.5), "mat_wood"));
    o->geoms.push_back(BoxGeom(f.Region(u - 0.12, u + 0.12, 0.1, 0.25, 0.5, 0.56), "mat_black"));
    o->geoms.push_back(BoxGeom(f.Region(u - sw / 2, u + sw / 2, 0.15, 0.2, 0.56, 0.56 + sh), "mat_black"));
  });
}

void TableGeoms(const Box& whole, double top, Object* o) {
  const double x0 = whole.lo[0], x1 = whole.hi[0], y0 = whole.lo[1], y1 = whole.hi[1];
  o->geoms.push_back(BoxGeom(Box{{x0, y0, top - 0.04}, {x1, y1, top}}, "mat_wood"));
  for (double x : {x0 + 0.05, x1 - 0.05})
    for (double y : {y0 + 0.05, y1 - 0.05})
      o->geoms.push_back(BoxGeom(Box::FromCentre(x, y, (top - 0.04) / 2, 0.025, 0.025, (top - 0.04) / 2), "mat_wood_dark"));
}

bool DiningTable(Placer& p, int room) {
  const double w = p.rng().Uniform(1.1, 1.5), d = p.rng().Uniform(0.75, 0.9);
  // The chairs stand inside the footprint's margin (0.5 m each long side).
  return p.PlaceInRoom(room, "dining_table", w, d + 1.0, 0.95, [&](const Box& whole, bool turn, Object* o) {
    Box top = whole;
    const int across = turn ? 0 : 1;  // the axis the chairs sit along
    top.lo[across] += 0.5;
    top.hi[across] -= 0.5;
    TableGeoms(top, 0.74, o);
    const int along = 1 - across;
    for (double side : {-1.0, 1.0}) {
      std::array<double, 3> c{0, 0, 0};
      c[along] = top.Centre(along);
      c[across] = top.Centre(across) + side * (top.Half(across) + 0.25);
      Box seat = Box::FromCentre(c[0], c[1], 0.44, 0.21, 0.21, 0.03);
      o->geoms.push_back(BoxGeom(seat, "mat_wood"));
      for (double a : {-0.17, 0.17})
        for (double b : {-0.17, 0.17})
          o->geoms.push_back(BoxGeom(Box::FromCentre(c[0] + a, c[1] + b, 0.205, 0.018, 0.018, 0.205), "mat_wood_dark"));
      std::array<double, 3> bc = c;
      bc[across] += side * 0.19;
      std::array<double, 3> half{0.2, 0.2, 0.22};
      half[across] = 0.02;
      o->geoms.push_back(BoxGeom(Box::FromCentre(bc[0], bc[1], 0.69, half[0], half[1], half[2]), "mat_wood"));
    }
  });
}

bool CoffeeTable(Placer& p, int room) {
  const double w = p.rng().Uniform(0.8, 1.1), d = p.rng().Uniform(0.45, 0.6);
  return p.PlaceInRoom(room, "coffee_table", w, d, 0.42, [&](const Box& whole, bool, Object* o) { TableGeoms(whole, 0.42, o); });
}

bool Plant(Placer& p, int room) {
  const double r = p.rng().Uniform(0.14, 0.2), fr = p.rng().Uniform(0.25, 0.35), fh = p.rng().Uniform(0.35, 0.6);
  return p.PlaceInRoom(room, "plant", 2 * fr, 2 * fr, 0.4 + 2 * fh, [&](const Box& whole, bool, Object* o) {
    const double cx = whole.Centre(0), cy = whole.Centre(1);
    o->geoms.push_back({"cylinder", {cx, cy, 0.2}, {r, 0.2, 0}, "mat_pot"});
    o->geoms.push_back({"ellipsoid", {cx, cy, 0.4 + fh}, {fr, fr, fh}, "mat_leaf"});
  });
}

// ------------------------------------------------------------------ distractors

bool WallpaperPanel(Placer& p, int room, int variant) {
  const double w = p.rng().Uniform(1.0, 2.0), h = p.rng().Uniform(1.2, 1.9);
  const std::string tex = "wallpaper_" + std::to_string(variant);
  const bool ok = p.PlaceOnWall(room, "wallpaper_panel", w, 0.012, 0.3 + h, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.012, 0.3, 0.3 + h), "mat_" + tex));
    o->texture = "tex_" + tex;
  }, 0.1);
  if (ok) {
    Apartment& a = p.apt();
    a.textures.push_back({"tex_" + tex, "procedural/wallpaper_" + std::to_string(variant % 2), {256, 256}, {}});
    a.materials.push_back({"mat_" + tex, {1, 1, 1, 1}, "tex_" + tex, 4, true});
  }
  return ok;
}

bool FloorTiles(Placer& p, int room, int variant) {
  const double w = p.rng().Uniform(1.4, 2.4), d = p.rng().Uniform(1.4, 2.4);
  const std::string tex = "tiles_" + std::to_string(variant);
  const bool ok = p.PlaceInRoom(room, "floor_tiles", w, d, 0.004, [&](const Box& whole, bool, Object* o) {
    o->geoms.push_back(BoxGeom(whole, "mat_" + tex));
    o->texture = "tex_" + tex;
  });
  if (ok) {
    Apartment& a = p.apt();
    a.textures.push_back({"tex_" + tex, "procedural/tiles_" + std::to_string(variant % 2), {256, 256}, {}});
    a.materials.push_back({"mat_" + tex, {1, 1, 1, 1}, "tex_" + tex, 1.25, true});
  }
  return ok;
}

bool Window(Placer& p, int room) {
  const double w = p.rng().Uniform(0.9, 1.6), h = p.rng().Uniform(0.9, 1.3), zc = 1.45;
  return p.PlaceOnWall(room, "window", w + 0.1, 0.03, zc + h / 2 + 0.05, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.02, zc - h / 2, zc + h / 2), "mat_window"));
    const double e = w / 2 + 0.05;
    o->geoms.push_back(BoxGeom(f.Region(u - e, u + e, 0.0, 0.03, zc - h / 2 - 0.05, zc - h / 2), "mat_cabinet"));
    o->geoms.push_back(BoxGeom(f.Region(u - e, u + e, 0.0, 0.03, zc + h / 2, zc + h / 2 + 0.05), "mat_cabinet"));
    o->geoms.push_back(BoxGeom(f.Region(u - e, u - w / 2, 0.0, 0.03, zc - h / 2, zc + h / 2), "mat_cabinet"));
    o->geoms.push_back(BoxGeom(f.Region(u + w / 2, u + e, 0.0, 0.03, zc - h / 2, zc + h / 2), "mat_cabinet"));
  }, 0.1);
}

bool Panel(Placer& p, int room) {
  Rng& rng = p.rng();
  const double w = rng.Uniform(0.5, 1.1), h = rng.Uniform(0.4, 0.9), zc = rng.Uniform(1.1, 1.6);
  const auto c = HsvToRgb(rng.Uniform(0, 360), rng.Uniform(0.4, 0.9), rng.Uniform(0.4, 0.9));
  return p.PlaceOnWall(room, "panel", w, 0.015, zc + h / 2, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.015, zc - h / 2, zc + h / 2), "mat_book",
                               Rgb(c[0], c[1], c[2])));
  });
}

// Draws `n` pool images without replacement from `from`.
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
    if (d.vertical) out.push_back(Box{{d.line - 1.0, a0, 0}, {d.line + 1.0, a1, kWallHeightM}});
    else out.push_back(Box{{a0, d.line - 1.0, 0}, {a1, d.line + 1.0, kWallHeightM}});
  }
  return out;
}

bool Furnish(Rng& rng, Apartment* a, std::string* why) {
  const GenerateOptions& o = a->options;
  const int k = static_cast<int>(a->layout.rooms.size());
  // Roles: the kitchen holds the fridge, the study the books (the living room when there are two rooms).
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
  for (int i = 0; i < static_cast<int>(ImagePool().size()); ++i) (ImagePool()[i].Real() ? real : drawn).push_back(i);
  const int n_posters = rng.Int(o.posters_min, o.posters_max);
  const int n_photo = static_cast<int>(std::lround(n_posters * o.photo_share));
  std::vector<int> images = Draw(rng, real, n_photo);
  for (int i : Draw(rng, drawn, n_posters - n_photo)) images.push_back(i);
  for (int i = static_cast<int>(images.size()); i > 1; --i) std::swap(images[i - 1], images[rng.Int(0, i - 1)]);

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
  auto some = [&](double base) { return static_cast<int>(std::lround(base * d * rng.Uniform(0.6, 1.4))); };
  // Big clutter before the posters so walls fill realistically.
  for (int i = 0; i < some(1.0); ++i) Sofa(p, living);
  for (int i = 0; i < some(1.0); ++i) Tv(p, living);
  for (int i = 0; i < some(1.5); ++i) Cabinet(p, kitchen);
  for (int r = 0; r < k; ++r) {
    if (a->room_roles[r] == "bedroom" || a->room_roles[r] == "study") {
      for (int i = 0; i < some(1.0); ++i) Wardrobe(p, r);
    }
    if (a->room_roles[r] == "office" || a->room_roles[r] == "hall") {
      for (int i = 0; i < some(1.0); ++i) Cabinet(p, r);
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
    const double aspect = pi.kind == "recipe" ? recipe::DesignAspect(pi.id.substr(7)) : aspects[rng.Int(0, 4)];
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
    *why = "placed " + std::to_string(placed) + " posters, fewer than posters_min = " + std::to_string(o.posters_min);
    return false;
  }

  for (int i = 0; i < some(1.0); ++i) DiningTable(p, kitchen);
  for (int i = 0; i < some(1.0); ++i) CoffeeTable(p, living);
  for (int r = 0; r < k; ++r) {
    for (int i = 0; i < some(0.7); ++i) Plant(p, r);
  }
  int variant = 0;
  for (int i = 0; i < some(1.0); ++i) WallpaperPanel(p, rng.Int(0, k - 1), variant++);
  for (int i = 0; i < some(1.0); ++i) FloorTiles(p, rng.Int(0, k - 1), variant++);
  for (int i = 0; i < some(1.5); ++i) Window(p, rng.Int(0, k - 1));
  for (int i = 0; i < some(2.5); ++i) Panel(p, rng.Int(0, k - 1));
  return true;
}

}  // namespace salsa::sim::apartment
