// World: the scene geometry at laser height — cross-sections, the truth grid,
// and blocked-path checks.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <sstream>

#include "sim/errors.h"
#include "sim/world.h"
#include "sim/world_impl.h"

namespace salsa::sim {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
constexpr double kSliver_m = 1e-9;

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; counter-clockwise, no repeated points.
std::vector<Vec2> ConvexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 1e-15) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Is the geom-local point inside the (convex) primitive?
bool InsideLocal(int type, const double* size, const Vec3& q) {
  switch (type) {
    case mjGEOM_SPHERE:
      return q.squaredNorm() <= size[0] * size[0];
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(q.z(), -size[1], size[1]);
      return (q - Vec3(0, 0, z)).squaredNorm() <= size[0] * size[0];
    }
    case mjGEOM_ELLIPSOID:
      return std::pow(q.x() / size[0], 2) + std::pow(q.y() / size[1], 2) +
                 std::pow(q.z() / size[2], 2) <=
             1.0;
    case mjGEOM_CYLINDER:
      return std::abs(q.z()) <= size[1] && q.head<2>().squaredNorm() <= size[0] * size[0];
    default:
      return false;
  }
}

// Cross-section of a box (centre c, half sizes h, in the geom frame) with the plane z = height.
std::vector<Vec2> BoxSection(const Vec3& p, const Eigen::Matrix3d& R, const LocalBox& box,
                             double height) {
  Vec3 corner[8];
  for (int s = 0; s < 8; ++s) {
    const Vec3 local = box.center + Vec3((s & 1) ? box.half.x() : -box.half.x(),
                                         (s & 2) ? box.half.y() : -box.half.y(),
                                         (s & 4) ? box.half.z() : -box.half.z());
    corner[s] = p + R * local;
  }
  std::vector<Vec2> pts;
  for (int a = 0; a < 8; ++a) {
    if (std::abs(corner[a].z() - height) < 1e-12) pts.push_back(corner[a].head<2>());
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;  // each edge once: from the corner without the bit
      const double za = corner[a].z() - height, zb = corner[b].z() - height;
      if ((za < 0 && zb > 0) || (za > 0 && zb < 0)) {
        const double t = za / (za - zb);
        pts.push_back((corner[a] + t * (corner[b] - corner[a])).head<2>());
      }
    }
  }
  return ConvexHull(pts);
}

// Cross-section of a round primitive by radial bisection from an interior point.
std::vector<Vec2> RoundSection(int type, const double* size, double rbound, const Vec3& p,
                               const Eigen::Matrix3d& R, double height) {
  auto inside = [&](const Vec2& xy) {
    return InsideLocal(type, size, R.transpose() * (Vec3(xy.x(), xy.y(), height) - p));
  };
  // Candidates for an interior point: below/above the centre, and where the local z axis meets the
  // plane.
  std::vector<Vec2> candidates{p.head<2>()};
  const Vec3 axis = R.col(2);
  if (std::abs(axis.z()) > 1e-9)
    candidates.push_back((p + axis * ((height - p.z()) / axis.z())).head<2>());
  for (const Vec2& c : candidates) {
    if (!inside(c)) continue;
    std::vector<Vec2> poly;
    constexpr int kDirections = 72;
    for (int i = 0; i < kDirections; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kDirections;
      const Vec2 dir(std::cos(a), std::sin(a));
      double in = 0.0, out = 2.0 * rbound + 1e-6;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (in + out);
        (inside(c + mid * dir) ? in : out) = mid;
      }
      poly.push_back(c + in * dir);
    }
    return ConvexHull(poly);
  }
  return {};
}

void Project(const std::vector<Vec2>& poly, const Vec2& axis, double* lo, double* hi) {
  *lo = 1e300, *hi = -1e300;
  for (const Vec2& v : poly) {
    const double s = v.dot(axis);
    *lo = std::min(*lo, s), *hi = std::max(*hi, s);
  }
}

// Separating-axis test: do the convex polygons overlap by more than a sliver?
bool Overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Vec2 e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      if (e.norm() < 1e-15) continue;
      const Vec2 axis = Vec2(-e.y(), e.x()).normalized();
      double a0, a1, b0, b1;
      Project(a, axis, &a0, &a1);
      Project(b, axis, &b0, &b1);
      if (std::min(a1, b1) - std::max(a0, b0) <= kSliver_m) return false;
    }
  }
  return true;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = Cross(c, d, a), d2 = Cross(c, d, b), d3 = Cross(a, b, c), d4 = Cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool InsidePolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (Cross(poly[i], poly[(i + 1) % poly.size()], p) < 0) return false;
  }
  return true;
}

// Distance from segment ab to a convex polygon (0 when they touch or overlap).
double SegmentPolygonDistance(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly) {
  if (InsidePolygon(poly, a) || InsidePolygon(poly, b)) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& c = poly[i];
    const Vec2& d = poly[(i + 1) % poly.size()];
    if (SegmentsCross(a, b, c, d)) return 0.0;
    best = std::min({best, PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                     PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
  }
  return best;
}

}  // namespace

void World::Impl::BuildGeometry() {
  geom_box.assign(m->ngeom, LocalBox{});
  for (int g = 0; g < m->ngeom; ++g) {
    const double* s = m->geom_size + 3 * g;
    LocalBox& box = geom_box[g];
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        box.half = Vec3(s[0], s[1], s[2]);
        break;
      case mjGEOM_SPHERE:
        box.half = Vec3(s[0], s[0], s[0]);
        break;
      case mjGEOM_CAPSULE:
        box.half = Vec3(s[0], s[0], s[1] + s[0]);
        break;
      case mjGEOM_CYLINDER:
        box.half = Vec3(s[0], s[0], s[1]);
        break;
      case mjGEOM_ELLIPSOID:
        box.half = Vec3(s[0], s[1], s[2]);
        break;
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
        for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
          const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
          const Vec3 q(p[0], p[1], p[2]);
          lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
        }
        if (m->mesh_vertnum[mesh] > 0) box.center = 0.5 * (lo + hi), box.half = 0.5 * (hi - lo);
        break;
      }
      default:
        box.half = Vec3::Constant(m->geom_rbound[g]);  // planes, height fields: not used
    }
  }
  sections = SectionsAt(options.laser.height_m);
  // The robot is a body from the floor up to its camera: a table top above the
  // laser plane blocks it as much as the table's legs do. Clearance checks use
  // the cross-sections at heights from 5 cm (a rug or a floor box is driven
  // over) to the camera, no more than 0.2 m apart, and at the laser.
  const double top = std::max(options.camera.height_m, options.laser.height_m);
  constexpr double kLow = 0.05;
  const int steps = std::max(1, static_cast<int>(std::ceil((top - kLow) / 0.2)));
  body_sections = sections;
  for (int k = 0; k <= steps; ++k) {
    std::vector<CrossSection> more = SectionsAt(kLow + (top - kLow) * k / steps);
    body_sections.insert(body_sections.end(), std::make_move_iterator(more.begin()),
                         std::make_move_iterator(more.end()));
  }
}

std::vector<CrossSection> World::Impl::SectionsAt(double height) const {
  std::vector<CrossSection> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == robot_body) continue;
    const int type = m->geom_type[g];
    if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD) continue;
    const Vec3 p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    if (std::abs(p.z() - height) > m->geom_rbound[g] + 1e-9 && m->geom_rbound[g] > 0) continue;
    Eigen::Matrix3d R;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) R(a, b) = d->geom_xmat[9 * g + 3 * a + b];
    CrossSection cs;
    cs.geom_id = g;
    if (type == mjGEOM_BOX || type == mjGEOM_MESH) {
      cs.polygon = BoxSection(p, R, geom_box[g], height);
    } else {
      cs.polygon = RoundSection(type, m->geom_size + 3 * g, m->geom_rbound[g], p, R, height);
    }
    if (cs.polygon.size() >= 3) out.push_back(std::move(cs));
  }
  return out;
}

std::optional<PlaneExtent> World::LaserPlaneExtent() const {
  const Impl& w = *impl_;
  if (w.sections.empty()) return std::nullopt;
  PlaneExtent e{1e300, 1e300, -1e300, -1e300};
  for (const auto& cs : w.sections) {
    for (const Vec2& v : cs.polygon) {
      e.min_x_m = std::min(e.min_x_m, v.x()), e.min_y_m = std::min(e.min_y_m, v.y());
      e.max_x_m = std::max(e.max_x_m, v.x()), e.max_y_m = std::max(e.max_y_m, v.y());
    }
  }
  return e;
}

TruthGrid World::RasterizeTruthGrid(double cell_m) const {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw InputError("truth grid cell_m must be > 0, got " + std::to_string(cell_m));
  }
  const Impl& w = *impl_;
  const std::optional<PlaneExtent> extent = LaserPlaneExtent();
  if (!extent) {
    std::ostringstream m;
    m << "no scene geometry crosses the laser plane at z = " << w.options.laser.height_m
      << " m (laser.height_m): the laser and the occupancy grids need walls there";
    throw InputError(m.str());
  }
  const double x0 = extent->min_x_m, y0 = extent->min_y_m, x1 = extent->max_x_m,
               y1 = extent->max_y_m;
  const double cells = TruthGridCells(*extent, cell_m);
  if (!(cells <= kMaxTruthGridCells)) {
    std::ostringstream m;
    m << "a grid of " << cell_m << " m cells over the scene's " << (x1 - x0) << " m x " << (y1 - y0)
      << " m has " << cells << " cells, more than the limit of " << kMaxTruthGridCells
      << " (grid.cell_m)";
    throw InputError(m.str());
  }
  TruthGrid grid;
  grid.cell_m = cell_m;
  grid.min_x_m = x0, grid.min_y_m = y0, grid.max_x_m = x1, grid.max_y_m = y1;
  // One free cell of margin, origin on a multiple of the cell size.
  grid.origin_x_m = (std::floor(x0 / cell_m) - 1) * cell_m;
  grid.origin_y_m = (std::floor(y0 / cell_m) - 1) * cell_m;
  grid.width = static_cast<int>(std::ceil((x1 - grid.origin_x_m) / cell_m)) + 1;
  grid.height = static_cast<int>(std::ceil((y1 - grid.origin_y_m) / cell_m)) + 1;
  grid.occupied.assign(static_cast<std::size_t>(grid.width) * grid.height, 0);
  for (const auto& cs : w.sections) {
    double px0 = 1e300, py0 = 1e300, px1 = -1e300, py1 = -1e300;
    for (const Vec2& v : cs.polygon) {
      px0 = std::min(px0, v.x()), py0 = std::min(py0, v.y()), px1 = std::max(px1, v.x()),
      py1 = std::max(py1, v.y());
    }
    const int ix0 = std::max(0, grid.CellX(px0)), ix1 = std::min(grid.width - 1, grid.CellX(px1));
    const int iy0 = std::max(0, grid.CellY(py0)), iy1 = std::min(grid.height - 1, grid.CellY(py1));
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        std::uint8_t& cell = grid.occupied[static_cast<std::size_t>(iy) * grid.width + ix];
        if (cell) continue;
        const double cx = grid.origin_x_m + ix * cell_m, cy = grid.origin_y_m + iy * cell_m;
        const std::vector<Vec2> square{
            {cx, cy}, {cx + cell_m, cy}, {cx + cell_m, cy + cell_m}, {cx, cy + cell_m}};
        if (Overlap(cs.polygon, square)) cell = 1;
      }
    }
  }
  return grid;
}

std::optional<Blocker> World::FindBlocker(const Pose2D& a, const Pose2D& b,
                                          double clearance_m) const {
  const Impl& w = *impl_;
  const Vec2 pa(a.x_m, a.y_m), pb(b.x_m, b.y_m);
  std::optional<Blocker> best;
  double best_from_a = 1e300;
  for (const auto& cs : w.body_sections) {
    const double dist = SegmentPolygonDistance(pa, pb, cs.polygon);
    if (dist > 0.0 && dist >= clearance_m) continue;
    // Among blockers, the one nearest to the start.
    const double from_a = SegmentPolygonDistance(pa, pa, cs.polygon);
    if (best && from_a >= best_from_a) continue;
    best_from_a = from_a;
    Blocker blk;
    blk.geom_id = cs.geom_id;
    blk.geom_name = GeomName(cs.geom_id);
    blk.body_name = BodyName(w.m->geom_bodyid[cs.geom_id]);
    blk.clearance_m = dist;
    best = blk;
  }
  return best;
}

bool World::SegmentBlocked(const Pose2D& a, const Pose2D& b, double clearance_m,
                           std::string* what) const {
  const auto blocker = FindBlocker(a, b, clearance_m);
  if (blocker && what) *what = blocker->Describe();
  return blocker.has_value();
}

std::string Blocker::Describe() const {
  const std::string geom =
      geom_name.empty() ? "unnamed geom " + std::to_string(geom_id) : "geom '" + geom_name + "'";
  return geom + " of body '" + body_name + "'";
}

}  // namespace salsa::sim
