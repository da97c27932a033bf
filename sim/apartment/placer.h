// Placing objects in an apartment (furnish.cc, features.cc, clutter.cc):
// wall frames (a room side seen from inside), geom and colour helpers, and
// the Placer that keeps objects apart, off doorways and inside their rooms.
// Internal to sim/apartment.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sim/apartment/apartment.h"
#include "sim/apartment/furnish.h"
#include "sim/apartment/rng.h"

namespace salsa::sim::apartment {

inline constexpr double kGap = 0.03;  // between placed objects

// A room side seen from inside: along-wall coordinate u, distance from the wall face d.
struct WallFrame {
  Side side;
  double face;
  std::array<double, 2> n{0, 0};  // into the room
  WallFrame(const WallSpan& s) : side(s.side), face(s.line) {
    switch (side) {
      case Side::kSouth:
        n = {0, 1};
        break;
      case Side::kNorth:
        n = {0, -1};
        break;
      case Side::kWest:
        n = {1, 0};
        break;
      case Side::kEast:
        n = {-1, 0};
        break;
    }
  }
  bool AlongX() const { return side == Side::kSouth || side == Side::kNorth; }
  std::array<double, 2> At(double u, double d) const {
    return AlongX() ? std::array<double, 2>{u, face + n[1] * d}
                    : std::array<double, 2>{face + n[0] * d, u};
  }
  Box Region(double u0, double u1, double d0, double d1, double z0, double z1) const {
    const auto a = At(u0, d0), b = At(u1, d1);
    return Box{{std::min(a[0], b[0]), std::min(a[1], b[1]), z0},
               {std::max(a[0], b[0]), std::max(a[1], b[1]), z1}};
  }
};

inline Geom BoxGeom(const Box& b, const std::string& material, const std::string& rgba = "") {
  return {"box",
          {b.Centre(0), b.Centre(1), b.Centre(2)},
          {b.Half(0), b.Half(1), b.Half(2)},
          material,
          rgba};
}

inline Box BoundsOf(const std::vector<Geom>& geoms) {
  Box u = Box::FromCentre(geoms[0].pos[0], geoms[0].pos[1], geoms[0].pos[2], 0, 0, 0);
  for (const Geom& g : geoms) {
    double hx = g.size[0], hy = g.size[1], hz = g.size[2];
    if (g.type == "cylinder") hx = hy = g.size[0], hz = g.size[1];
    if (g.type == "sphere") hx = hy = hz = g.size[0];
    u = u.Union(Box::FromCentre(g.pos[0], g.pos[1], g.pos[2], hx, hy, hz));
  }
  return u;
}

inline std::string Rgb(double r, double g, double b) {
  char s[64];
  std::snprintf(s, sizeof s, "%.3f %.3f %.3f 1", r, g, b);
  return s;
}

std::array<double, 3> HsvToRgb(double h, double s, double v);

// A colour drawn uniformly in HSV ranges. The draws are sequenced: value, then
// saturation, then hue (three draws as arguments of one call would be
// evaluated in an order the compiler chooses).
inline std::array<double, 3> RandomHsv(Rng& rng, double h0, double h1, double s0, double s1,
                                       double v0, double v1) {
  const double v = rng.Uniform(v0, v1);
  const double s = rng.Uniform(s0, s1);
  const double h = rng.Uniform(h0, h1);
  return HsvToRgb(h, s, v);
}

inline std::array<double, 3> HsvToRgb(double h, double s, double v) {
  const double c = v * s, hp = std::fmod(h, 360.0) / 60.0,
               x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1)
    r = c, g = x;
  else if (hp < 2)
    r = x, g = c;
  else if (hp < 3)
    g = c, b = x;
  else if (hp < 4)
    g = x, b = c;
  else if (hp < 5)
    r = x, b = c;
  else
    r = c, b = x;
  const double m = v - c;
  return {r + m, g + m, b + m};
}

// Tanner Helland's fit of a black body's colour, normalised to its brightest channel.
class Placer {
 public:
  Placer(Rng& rng, Apartment* a)
      : rng_(rng), a_(*a), spans_(WallSpans(a->layout)), blocked_(DoorKeepOuts(a->layout)) {}

  bool Free(const Box& b) const {
    for (const Box& k : blocked_) {
      if (b.Overlaps(k, kGap)) return false;
    }
    for (const Object& o : a_.objects) {
      if (b.Overlaps(o.bounds, kGap)) return false;
    }
    const Rect& in = RoomInterior(b);
    return b.lo[0] >= in.x0 - 1e-9 && b.hi[0] <= in.x1 + 1e-9 && b.lo[1] >= in.y0 - 1e-9 &&
           b.hi[1] <= in.y1 + 1e-9;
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
      *u = rng_.Chance(0.5) ? lo + rng_.Uniform(0.0, std::min(0.3, hi - lo))
                            : hi - rng_.Uniform(0.0, std::min(0.3, hi - lo));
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

  // A wall-mounted box object of plain geoms (sofa, cabinet, ...). `build` fills geoms in
  // wall-frame boxes.
  template <typename Build>
  bool PlaceOnWall(int room, const std::string& kind, double width, double depth, double height,
                   Build build, double p_corner = 0.3) {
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
  bool PlaceInRoom(int room, const std::string& kind, double w, double d, double height,
                   Build build) {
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

}  // namespace salsa::sim::apartment
