#include "sim/apartment/layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace salsa::sim::apartment {
namespace {

constexpr double kEps = 1e-6;
constexpr double kMinRoomSideM = 2.6;
constexpr double kJunctionMarginM = 0.4;  // doorway edge to the end of the shared wall

double Snap(double v) {
  return std::round(v * 20.0) / 20.0;
}  // 5 cm grid

struct Shared {
  int a, b;
  bool vertical;
  double line, lo, hi;
};

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Solid intervals of [lo, hi] once the doorways on this wall line are cut out.
std::vector<std::pair<double, double>> CutDoors(double lo, double hi,
                                                const std::vector<const Door*>& doors,
                                                double margin) {
  std::vector<std::pair<double, double>> gaps;
  for (const Door* d : doors)
    gaps.push_back({d->centre - d->width / 2 - margin, d->centre + d->width / 2 + margin});
  std::sort(gaps.begin(), gaps.end());
  std::vector<std::pair<double, double>> out;
  double at = lo;
  for (const auto& [g0, g1] : gaps) {
    if (g0 > at + kEps) out.push_back({at, std::min(g0, hi)});
    at = std::max(at, g1);
  }
  if (hi > at + kEps) out.push_back({at, hi});
  return out;
}

// The doors on a room's side (line coordinate `line`, running along x when !vertical).
std::vector<const Door*> DoorsOn(const Layout& l, bool vertical, double line, double lo,
                                 double hi) {
  std::vector<const Door*> out;
  for (const Door& d : l.doors) {
    if (d.vertical == vertical && std::abs(d.line - line) < kEps && d.centre > lo && d.centre < hi)
      out.push_back(&d);
  }
  return out;
}

void AddWalls(Layout* l) {
  const double W = l->width_m, H = l->height_m;
  for (int r = 0; r < static_cast<int>(l->rooms.size()); ++r) {
    const Rect& c = l->rooms[r].cell;
    const std::string base = l->rooms[r].name + "_wall_";
    // South and north sides run along x; west and east along y.
    struct S {
      const char* name;
      bool vertical;
      double line;
      bool outer;
      double sign;  // +1: the room lies on the +axis side of the line
    };
    const S sides[4] = {{"south", false, c.y0, c.y0 < kEps, +1},
                        {"north", false, c.y1, c.y1 > H - kEps, -1},
                        {"west", true, c.x0, c.x0 < kEps, +1},
                        {"east", true, c.x1, c.x1 > W - kEps, -1}};
    for (const S& s : sides) {
      // Along-wall extent: full cell for south/north (closing the corners), interior for west/east.
      double lo = s.vertical ? l->rooms[r].interior.y0 : c.x0;
      double hi = s.vertical ? l->rooms[r].interior.y1 : c.x1;
      if (s.outer && !s.vertical) {
        if (c.x0 < kEps) lo -= kOuterWallM;
        if (c.x1 > W - kEps) hi += kOuterWallM;
      }
      if (s.outer && s.vertical) {
        lo = c.y0 < kEps ? -kOuterWallM : c.y0;
        hi = c.y1 > H - kEps ? H + kOuterWallM : c.y1;
      }
      // Across: the leaf on the room's side of the line (inner), or outside the house (outer).
      double a0, a1;
      if (s.outer) {
        a0 = s.sign > 0 ? s.line - kOuterWallM : s.line;
        a1 = s.sign > 0 ? s.line : s.line + kOuterWallM;
      } else {
        a0 = s.sign > 0 ? s.line : s.line - kInnerLeafM;
        a1 = s.sign > 0 ? s.line + kInnerLeafM : s.line;
      }
      const auto doors =
          s.outer ? std::vector<const Door*>{} : DoorsOn(*l, s.vertical, s.line, lo, hi);
      int k = 0;
      auto push = [&](double u0, double u1, double z0, double z1, const std::string& what) {
        Box b;
        if (s.vertical)
          b = Box{{a0, u0, z0}, {a1, u1, z1}};
        else
          b = Box{{u0, a0, z0}, {u1, a1, z1}};
        l->walls.push_back({base + s.name + what + std::to_string(k++), b, r});
      };
      for (const auto& [u0, u1] : CutDoors(lo, hi, doors, 0.0))
        push(u0, u1, 0.0, kWallHeightM, "_");
      for (const Door* d : doors)
        push(d->centre - d->width / 2, d->centre + d->width / 2, kDoorHeightM, kWallHeightM,
             "_lintel_");
    }
  }
}

}  // namespace

std::optional<Layout> DrawLayout(Rng& rng, double W, double H, int rooms, double door_min_m,
                                 double door_max_m) {
  std::vector<Rect> cells = {{0, 0, W, H}};
  while (static_cast<int>(cells.size()) < rooms) {
    std::vector<int> order(cells.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return cells[a].Width() * cells[a].Height() > cells[b].Width() * cells[b].Height();
    });
    bool split = false;
    for (int i : order) {
      const Rect c = cells[i];
      const bool along_x =
          std::abs(c.Width() - c.Height()) < 1.0 ? rng.Chance(0.5) : c.Width() > c.Height();
      const double len = along_x ? c.Width() : c.Height();
      const double t = Snap(len * rng.Uniform(0.38, 0.62));
      if (t < kMinRoomSideM || len - t < kMinRoomSideM) continue;
      Rect a = c, b = c;
      if (along_x)
        a.x1 = b.x0 = c.x0 + t;
      else
        a.y1 = b.y0 = c.y0 + t;
      cells[i] = a;
      cells.push_back(b);
      split = true;
      break;
    }
    if (!split) return std::nullopt;
  }

  Layout l;
  l.width_m = W;
  l.height_m = H;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Rect& c = cells[i];
    Rect in = c;
    if (c.x0 > kEps) in.x0 += kInnerLeafM;
    if (c.x1 < W - kEps) in.x1 -= kInnerLeafM;
    if (c.y0 > kEps) in.y0 += kInnerLeafM;
    if (c.y1 < H - kEps) in.y1 -= kInnerLeafM;
    l.rooms.push_back({"room_" + std::to_string(i), c, in});
  }

  // Shared walls long enough for the widest doorway.
  std::vector<Shared> shared;
  for (int a = 0; a < rooms; ++a) {
    for (int b = a + 1; b < rooms; ++b) {
      const Rect &p = cells[a], &q = cells[b];
      for (int v = 0; v < 2; ++v) {
        const bool vertical = v == 0;
        const double pl = vertical ? p.x1 : p.y1, ql = vertical ? q.x0 : q.y0;
        const double pl2 = vertical ? p.x0 : p.y0, ql2 = vertical ? q.x1 : q.y1;
        double line;
        if (std::abs(pl - ql) < kEps)
          line = pl;
        else if (std::abs(pl2 - ql2) < kEps)
          line = pl2;
        else
          continue;
        const double lo = vertical ? std::max(p.y0, q.y0) : std::max(p.x0, q.x0);
        const double hi = vertical ? std::min(p.y1, q.y1) : std::min(p.x1, q.x1);
        if (hi - lo >= door_min_m + 2 * kJunctionMarginM) {
          shared.push_back({a, b, vertical, line, lo, hi});
          l.adjacency.push_back({a, b});
        }
      }
    }
  }
  // A random spanning tree of the shared walls, plus one more edge for a cycle
  // (three rooms or more), plus each remaining edge with probability 1/4.
  for (std::size_t i = shared.size(); i > 1; --i)
    std::swap(shared[i - 1], shared[rng.Int(0, static_cast<int>(i) - 1)]);
  std::vector<int> parent(rooms);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Shared> chosen, spare;
  for (const Shared& s : shared) {
    const int ra = Find(parent, s.a), rb = Find(parent, s.b);
    if (ra != rb) {
      parent[ra] = rb;
      chosen.push_back(s);
    } else {
      spare.push_back(s);
    }
  }
  if (static_cast<int>(chosen.size()) != rooms - 1) return std::nullopt;
  if (rooms >= 3) {
    if (spare.empty()) return std::nullopt;
    chosen.push_back(spare.front());
    for (std::size_t i = 1; i < spare.size(); ++i) {
      if (rng.Chance(0.25)) chosen.push_back(spare[i]);
    }
  }
  for (const Shared& s : chosen) {
    const double room_for = s.hi - s.lo - 2 * kJunctionMarginM;
    const double w = Snap(rng.Uniform(door_min_m, std::min(door_max_m, room_for)));
    const double c =
        Snap(rng.Uniform(s.lo + kJunctionMarginM + w / 2, s.hi - kJunctionMarginM - w / 2));
    l.doors.push_back({s.a, s.b, s.vertical, s.line, c, w});
  }
  AddWalls(&l);
  return l;
}

int RoomAt(const Layout& l, double x, double y) {
  for (int i = 0; i < static_cast<int>(l.rooms.size()); ++i) {
    if (l.rooms[i].interior.Contains(x, y)) return i;
  }
  return -1;
}

std::vector<WallSpan> WallSpans(const Layout& l) {
  std::vector<WallSpan> out;
  for (int r = 0; r < static_cast<int>(l.rooms.size()); ++r) {
    const Rect& c = l.rooms[r].cell;
    const Rect& in = l.rooms[r].interior;
    struct S {
      Side side;
      bool vertical;
      double line, face;
    };
    const S sides[4] = {{Side::kSouth, false, c.y0, in.y0},
                        {Side::kNorth, false, c.y1, in.y1},
                        {Side::kWest, true, c.x0, in.x0},
                        {Side::kEast, true, c.x1, in.x1}};
    for (const S& s : sides) {
      const double lo = s.vertical ? in.y0 : in.x0, hi = s.vertical ? in.y1 : in.x1;
      for (const auto& [u0, u1] :
           CutDoors(lo, hi, DoorsOn(l, s.vertical, s.line, lo - 1, hi + 1), 0.12)) {
        out.push_back({r, s.side, s.face, u0, u1});
      }
    }
  }
  return out;
}

bool DoorsConnect(const Layout& l) {
  const int n = static_cast<int>(l.rooms.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Door& d : l.doors) parent[Find(parent, d.room_a)] = Find(parent, d.room_b);
  for (int i = 1; i < n; ++i) {
    if (Find(parent, i) != Find(parent, 0)) return false;
  }
  return true;
}

}  // namespace salsa::sim::apartment
