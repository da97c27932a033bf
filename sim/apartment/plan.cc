#include "sim/apartment/plan.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace salsa::sim::apartment {
namespace {

struct P {
  double x, y;
};

double Dist(P a, P b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// 8-connected A* on the clearance map; cells with clearance below kPlanClearanceM
// are blocked, and low clearance costs extra so the path keeps to the middle.
std::vector<P> AStar(const ClearanceMap& m, P from, P to) {
  const int w = m.width(), h = m.height();
  auto cell = [&](P p) {
    return std::pair<int, int>{static_cast<int>((p.x - m.ox()) / m.cell()),
                               static_cast<int>((p.y - m.oy()) / m.cell())};
  };
  const auto [sx, sy] = cell(from);
  const auto [gx, gy] = cell(to);
  auto ok = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && m.AtCell(x, y) >= kPlanClearanceM;
  };
  if (!ok(sx, sy) || !ok(gx, gy)) return {};
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int start = sy * w + sx, goal = gy * w + gx;
  g[start] = 0;
  open.push({0, start});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [f, cur] = open.top();
    open.pop();
    if (cur == goal) break;
    const int cx = cur % w, cy = cur / w;
    if (f > g[cur] + std::hypot(cx - gx, cy - gy) * m.cell() + 1e-9) continue;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + dx[k], ny = cy + dy[k];
      if (!ok(nx, ny)) continue;
      const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * m.cell();
      const double penalty = 1.0 + 2.0 * std::max(0.0, 0.9 - m.AtCell(nx, ny));
      const double ng = g[cur] + step * penalty;
      const int ni = ny * w + nx;
      if (ng < g[ni]) {
        g[ni] = ng;
        parent[ni] = cur;
        open.push({ng + std::hypot(nx - gx, ny - gy) * m.cell(), ni});
      }
    }
  }
  if (parent[goal] < 0 && goal != start) return {};
  std::vector<P> out;
  for (int c = goal; c >= 0; c = parent[c]) {
    out.push_back({m.ox() + (c % w + 0.5) * m.cell(), m.oy() + (c / w + 0.5) * m.cell()});
    if (c == start) break;
  }
  std::reverse(out.begin(), out.end());
  out.front() = from;
  out.back() = to;
  return out;
}

// Line-of-sight reduction: from each kept point jump to the farthest point still in view.
std::vector<P> Reduce(const ClearanceMap& m, const std::vector<P>& pts) {
  std::vector<P> out = {pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    for (std::size_t k = pts.size() - 1; k > i + 1; --k) {
      if (m.SegmentClear(pts[i].x, pts[i].y, pts[k].x, pts[k].y, kLineClearanceM)) {
        j = k;
        break;
      }
    }
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

// The free point of a room farthest from everything (ties: the first in raster order).
P RoomCentre(const ClearanceMap& m, const Rect& r) {
  P best{r.CentreX(), r.CentreY()};
  double bd = -1;
  for (double y = r.y0 + 0.3; y <= r.y1 - 0.3; y += 0.1) {
    for (double x = r.x0 + 0.3; x <= r.x1 - 0.3; x += 0.1) {
      const double d = m.At(x, y);
      if (d > bd + 1e-9) bd = d, best = {x, y};
    }
  }
  return best;
}

// A free point of the room far from `avoid` (for lengthening the loop).
std::optional<P> FarPoint(const ClearanceMap& m, const Rect& r, const std::vector<P>& avoid,
                          Rng& rng) {
  std::optional<P> best;
  double bs = -1;
  for (int k = 0; k < 60; ++k) {
    const P p{rng.Uniform(r.x0 + 0.4, r.x1 - 0.4), rng.Uniform(r.y0 + 0.4, r.y1 - 0.4)};
    if (m.At(p.x, p.y) < kPlanClearanceM + 0.15) continue;
    double s = 1e9;
    for (const P& a : avoid) s = std::min(s, Dist(a, p));
    if (s > bs) bs = s, best = p;
  }
  return best;
}

// The longest simple cycle of the door graph (rooms in order), empty when none.
std::vector<int> LongestCycle(const Layout& l) {
  const int n = static_cast<int>(l.rooms.size());
  std::vector<std::vector<int>> adj(n);
  for (const Door& d : l.doors) {
    adj[d.room_a].push_back(d.room_b);
    adj[d.room_b].push_back(d.room_a);
  }
  for (auto& a : adj) std::sort(a.begin(), a.end());
  std::vector<int> best, cur;
  std::vector<bool> used(n, false);
  std::function<void(int, int)> dfs = [&](int start, int at) {
    for (int next : adj[at]) {
      if (next == start && cur.size() >= 3 && cur.size() > best.size()) best = cur;
      if (used[next] || next < start) continue;
      used[next] = true;
      cur.push_back(next);
      dfs(start, next);
      cur.pop_back();
      used[next] = false;
    }
  };
  for (int s = 0; s < n; ++s) {
    used.assign(n, false);
    used[s] = true;
    cur = {s};
    dfs(s, s);
  }
  return best;
}

const Door* DoorBetween(const Layout& l, int a, int b) {
  for (const Door& d : l.doors) {
    if ((d.room_a == a && d.room_b == b) || (d.room_a == b && d.room_b == a)) return &d;
  }
  return nullptr;
}

// Door approach points: `depth` metres into room `from` and into room `to`.
std::pair<P, P> Through(const Layout& l, const Door& d, int from, double depth) {
  const Rect& rf = l.rooms[from].cell;
  double s;  // +1 when `from` lies on the low side of the line
  if (d.vertical)
    s = rf.CentreX() < d.line ? 1 : -1;
  else
    s = rf.CentreY() < d.line ? 1 : -1;
  if (d.vertical) return {{d.line - s * depth, d.centre}, {d.line + s * depth, d.centre}};
  return {{d.centre, d.line - s * depth}, {d.centre, d.line + s * depth}};
}

}  // namespace

ClearanceMap::ClearanceMap(const Apartment& a) {
  const double W = a.layout.width_m, H = a.layout.height_m;
  ox_ = -0.2;
  oy_ = -0.2;
  w_ = static_cast<int>(std::ceil((W + 0.4) / cell_));
  h_ = static_cast<int>(std::ceil((H + 0.4) / cell_));
  cv::Mat1b free(h_, w_, uchar(255));
  auto mark = [&](const Box& b) {
    const int x0 = std::max(0, static_cast<int>(std::floor((b.lo[0] - ox_) / cell_)));
    const int x1 = std::min(w_ - 1, static_cast<int>(std::floor((b.hi[0] - ox_) / cell_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.lo[1] - oy_) / cell_)));
    const int y1 = std::min(h_ - 1, static_cast<int>(std::floor((b.hi[1] - oy_) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) free(y, x) = 0;
  };
  // Outside the house counts as occupied.
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const double px = ox_ + (x + 0.5) * cell_, py = oy_ + (y + 0.5) * cell_;
      if (px < 0 || py < 0 || px > W || py > H) free(y, x) = 0;
    }
  for (const WallBox& wb : a.layout.walls) {
    if (wb.box.lo[2] < 1.5) mark(wb.box);
  }
  for (const Object& o : a.objects) {
    if (o.bounds.lo[2] < 1.2 && o.bounds.hi[2] > 0.02)
      mark(o.bounds);  // anything the robot's body could touch
  }
  cv::Mat1f d;
  cv::distanceTransform(free, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  dist_.resize(static_cast<std::size_t>(w_) * h_);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      // Distance from this cell's centre to the nearest occupied cell's edge.
      dist_[static_cast<std::size_t>(y) * w_ + x] =
          free(y, x) ? std::max(0.0f, (d(y, x) - 0.5f) * static_cast<float>(cell_)) : 0.0f;
    }
}

double ClearanceMap::At(double x, double y) const {
  const int ix = static_cast<int>(std::floor((x - ox_) / cell_)),
            iy = static_cast<int>(std::floor((y - oy_) / cell_));
  if (ix < 0 || iy < 0 || ix >= w_ || iy >= h_) return 0.0;
  return AtCell(ix, iy);
}

bool ClearanceMap::SegmentClear(double x0, double y0, double x1, double y1,
                                double clearance) const {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(len / (cell_ * 0.5))));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    if (At(x0 + t * (x1 - x0), y0 + t * (y1 - y0)) < clearance) return false;
  }
  return true;
}

bool PlanLoop(Rng& rng, Apartment* a, std::string* why) {
  const Layout& l = a->layout;
  const ClearanceMap m(*a);
  a->cycle = LongestCycle(l);
  const int n = static_cast<int>(l.rooms.size());

  // The tour: round the cycle (or room 0 when there is none); every room off the
  // cycle is visited by a detour out and back from the first toured room next to it.
  std::vector<int> seq;  // rooms in visiting order, consecutive ones share a door
  std::vector<bool> seen(n, false);
  std::function<void(int)> detour = [&](int r) {
    for (const Door& d : l.doors) {
      const int o = d.room_a == r ? d.room_b : d.room_b == r ? d.room_a : -1;
      if (o < 0 || seen[o]) continue;
      seen[o] = true;
      seq.push_back(o);
      detour(o);
      seq.push_back(r);
    }
  };
  const std::vector<int> ring = a->cycle.empty() ? std::vector<int>{0} : a->cycle;
  for (int r : ring) seen[r] = true;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    seq.push_back(ring[i]);
    detour(ring[i]);
  }
  seq.push_back(ring.front());  // closing the ring (or returning from the detours)
  // Collapse immediate repeats (a detour that returned to the room it came from is fine).
  a->tour.clear();
  for (int r : seq) {
    if (a->tour.empty() || a->tour.back() != r) a->tour.push_back(r);
  }
  if (std::count(seen.begin(), seen.end(), true) != n) {
    *why = "the door graph is not connected";
    return false;
  }

  // Targets: the start room's centre, then for each room change the two door
  // approach points and the new room's centre; back to the start.
  const P start = RoomCentre(m, l.rooms[a->tour.front()].interior);
  std::vector<std::vector<P>> legs;  // per visited room: its targets (centre plus extras)
  std::vector<P> targets = {start};
  std::vector<int> target_room = {a->tour.front()};
  for (std::size_t i = 1; i < a->tour.size(); ++i) {
    const int from = a->tour[i - 1], to = a->tour[i];
    const Door* d = DoorBetween(l, from, to);
    if (!d) {
      *why = "no door between consecutive rooms of the tour";
      return false;
    }
    const auto [pin, pout] = Through(l, *d, from, 0.7);
    targets.push_back(pin);
    target_room.push_back(from);
    targets.push_back(pout);
    target_room.push_back(to);
    if (i + 1 < a->tour.size()) {
      targets.push_back(RoomCentre(m, l.rooms[to].interior));
      target_room.push_back(to);
    }
  }
  targets.push_back(start);
  target_room.push_back(a->tour.front());

  // Each leg between two targets is planned and reduced on its own, so every
  // target (the door approach points above all) stays a waypoint.
  auto plan = [&](const std::vector<P>& t, std::vector<P>* pts) {
    pts->clear();
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      const std::vector<P> leg = AStar(m, t[i], t[i + 1]);
      if (leg.empty()) return false;
      const std::vector<P> reduced = Reduce(m, leg);
      if (!pts->empty()) pts->pop_back();
      pts->insert(pts->end(), reduced.begin(), reduced.end());
    }
    return true;
  };
  auto length = [](const std::vector<P>& w) {
    double s = 0;
    for (std::size_t i = 1; i < w.size(); ++i) s += Dist(w[i - 1], w[i]);
    return s;
  };
  std::vector<P> raw, way;
  const auto& o = a->options;
  for (int grow = 0;; ++grow) {
    if (!plan(targets, &raw)) {
      *why = "no path between two targets of the tour (furniture blocks the way)";
      return false;
    }
    way = raw;
    const double len = length(way);
    if (len > o.path_max_m) {
      *why = "the loop is longer than path_max_m (" + std::to_string(len) + " m)";
      return false;
    }
    if (len >= o.path_min_m) break;
    if (grow >= 12) {
      *why = "the loop stays shorter than path_min_m (" + std::to_string(len) + " m)";
      return false;
    }
    // Lengthen: one more point in a room, far from that room's targets, after its last target.
    const int pick = rng.Int(1, static_cast<int>(targets.size()) - 2);
    const int room = target_room[pick];
    const auto extra = FarPoint(m, l.rooms[room].interior, targets, rng);
    if (!extra) continue;
    targets.insert(targets.begin() + pick + 1, *extra);
    target_room.insert(target_room.begin() + pick + 1, room);
  }
  a->start = {start.x, start.y, 0.0};
  a->path.clear();
  for (std::size_t i = 1; i < way.size(); ++i) {
    if (Dist(way[i], way[i - 1]) < 0.05 && i + 1 < way.size()) continue;
    a->path.push_back({way[i].x, way[i].y});
  }
  a->path_length_m = length(way);
  return true;
}

}  // namespace salsa::sim::apartment
