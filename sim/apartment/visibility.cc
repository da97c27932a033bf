#include "sim/apartment/visibility.h"

#include <cmath>
#include <numbers>

namespace salsa::sim::apartment {
namespace {

// Does the open segment p -> q (excluding its last 2 cm) cross box b?
bool SegmentHits(const std::array<double, 3>& p, const std::array<double, 3>& q, const Box& b) {
  double t0 = 0.0, t1 = 1.0;
  const double len = std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                               (q[2] - p[2]) * (q[2] - p[2]));
  t1 = len > 0.02 ? 1.0 - 0.02 / len : 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = q[a] - p[a];
    if (std::abs(d) < 1e-12) {
      if (p[a] <= b.lo[a] || p[a] >= b.hi[a]) return false;
      continue;
    }
    double ta = (b.lo[a] - p[a]) / d, tb = (b.hi[a] - p[a]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return true;
}

double Wrap(double a) {
  while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}

}  // namespace

// ViewAngle for a camera at `pose` (defined below).
double ViewAngleFrom(const Apartment& a, std::size_t i, const Pose2D& pose);

double ViewAngle(const Apartment& a, std::size_t i, const Pose2D& pose) {
  const Object& o = a.objects[i];
  if (!o.feature) return -1;
  // The left camera (whose image is scored) sits baseline/2 to the robot's left.
  const Pose2D cam_pose{pose.x_m - std::sin(pose.theta_rad) * kCameraBaselineM / 2,
                        pose.y_m + std::cos(pose.theta_rad) * kCameraBaselineM / 2, pose.theta_rad};
  return ViewAngleFrom(a, i, cam_pose);
}

double ViewAngleFrom(const Apartment& a, std::size_t i, const Pose2D& pose) {
  const Object& o = a.objects[i];
  const std::array<double, 3> target{o.pos[0] + 0.03 * o.facing[0], o.pos[1] + 0.03 * o.facing[1],
                                     o.pos[2]};
  const double dx = target[0] - pose.x_m, dy = target[1] - pose.y_m,
               dz = target[2] - kCameraHeightM;
  const double range = std::hypot(dx, dy);
  if (range < 0.4 || range > kMaxViewRangeM) return -1;
  // Seen from the front: the camera within 75 degrees of the face's normal.
  if ((-dx * o.facing[0] - dy * o.facing[1]) / range < std::cos(75.0 * std::numbers::pi / 180.0))
    return -1;
  const double vfov = kCameraFovyDeg * std::numbers::pi / 180.0;
  const double half_h = std::atan(std::tan(vfov / 2) * kCameraAspect);
  const double bearing = Wrap(std::atan2(dy, dx) - pose.theta_rad);
  if (std::abs(bearing) > half_h - 0.05) return -1;
  if (std::abs(std::atan2(dz, range)) > vfov / 2 - 0.05) return -1;
  const double fx = 240.0 / std::tan(vfov / 2);
  const double cos_face = (-dx * o.facing[0] - dy * o.facing[1]) / range;
  if (o.width_m * cos_face * fx / range < kMinApparentPx) return -1;
  // Occlusion at five points of the face (its centre and 35 % of the way to
  // each edge): at least three must be in plain view, so a feature counts as
  // seen only when most of it is.
  const std::array<double, 3> cam{pose.x_m, pose.y_m, kCameraHeightM};
  const std::array<double, 2> along{-o.facing[1], o.facing[0]};
  const double du = 0.35 * o.width_m, dh = 0.35 * o.height_m;
  const std::array<std::array<double, 3>, 5> points = {{
      target,
      {target[0] + du * along[0], target[1] + du * along[1], target[2]},
      {target[0] - du * along[0], target[1] - du * along[1], target[2]},
      {target[0], target[1], target[2] + dh},
      {target[0], target[1], target[2] - dh},
  }};
  int clear = 0;
  for (const auto& q : points) {
    bool hit = false;
    for (const WallBox& w : a.layout.walls) hit = hit || SegmentHits(cam, q, w.box);
    for (std::size_t j = 0; j < a.objects.size() && !hit; ++j) {
      if (j == i || a.objects[j].kind == "floor_tiles") continue;
      hit = SegmentHits(cam, q, a.objects[j].bounds);
    }
    clear += !hit;
  }
  if (clear < 3) return -1;
  return std::abs(bearing);
}

std::vector<Visibility> VisibilityAlongPath(Apartment* a) {
  const DriveOptions drive;
  const std::vector<Pose2D> poses = DriveTrajectory(a->start, a->path, drive);
  const long every = static_cast<long>(std::lround(drive.tick_hz / kCameraRateHz));
  std::vector<Visibility> vis(a->objects.size());
  std::vector<double> best(a->objects.size(), 1e9);
  int frames = 0;
  for (std::size_t k = 0; k < poses.size(); k += static_cast<std::size_t>(every)) {
    ++frames;
    for (std::size_t i = 0; i < a->objects.size(); ++i) {
      const double ang = ViewAngle(*a, i, poses[k]);
      if (ang < 0) continue;
      ++vis[i].frames;
      if (ang < best[i]) best[i] = ang, vis[i].best_view = poses[k];
    }
  }
  a->camera_frames = frames;
  return vis;
}

double BestStartHeading(const Apartment& a) {
  double best_h = 0;
  int best_n = -1;
  for (int k = 0; k < 72; ++k) {
    const double h = Wrap(k * 5.0 * std::numbers::pi / 180.0);
    int n = 0;
    for (std::size_t i = 0; i < a.objects.size(); ++i)
      n += ViewAngle(a, i, {a.start.x_m, a.start.y_m, h}) >= 0;
    if (n > best_n) best_n = n, best_h = h;
  }
  return best_h;
}

}  // namespace salsa::sim::apartment
