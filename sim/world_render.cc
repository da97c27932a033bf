// World: stereo rendering, depth, segmentation and per-frame ground truth.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/world.h"
#include "sim/world_impl.h"

namespace salsa::sim {
namespace {

// mjr_readPixels rows are bottom-up RGB: flip and convert to BGR.
cv::Mat ToBgr(const std::vector<unsigned char>& rgb, int w, int h) {
  cv::Mat bgr(h, w, CV_8UC3);
  for (int r = 0; r < h; ++r) {
    const unsigned char* src = rgb.data() + static_cast<std::size_t>(h - 1 - r) * w * 3;
    unsigned char* dst = bgr.ptr<unsigned char>(r);
    for (int c = 0; c < w; ++c) {
      dst[3 * c] = src[3 * c + 2];
      dst[3 * c + 1] = src[3 * c + 1];
      dst[3 * c + 2] = src[3 * c];
    }
  }
  return bgr;
}

Eigen::Isometry3d CameraPose(const mjData* d, int cam) {
  Eigen::Matrix3d R_mj;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_mj(i, j) = d->cam_xmat[9 * cam + 3 * i + j];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // MuJoCo cameras look along -Z with +Y up; OpenCV's look along +Z with +Y down.
  T.linear() = R_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() =
      Eigen::Vector3d(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]);
  return T;
}

// Area of [a0, a1] x [b0, b1] (0 when empty).
double BoxArea(double a0, double a1, double b0, double b1) {
  return std::max(0.0, a1 - a0) * std::max(0.0, b1 - b0);
}

}  // namespace

void World::Impl::Render(int cam_id, bool segment) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = cam_id;
  scn.flags[mjRND_SEGMENT] = segment ? 1 : 0;
  scn.flags[mjRND_IDCOLOR] = segment ? 1 : 0;
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_STATIC | mjCAT_DYNAMIC, &scn);
  const mjrRect viewport{0, 0, options.camera.width_px, options.camera.height_px};
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  mjr_render(viewport, &scn, &con);
}

StereoFrame World::RenderStereo() {
  Impl& w = *impl_;
  if (!w.egl) throw std::logic_error("World::RenderStereo: the world was loaded without rendering");
  w.egl->MakeCurrent();
  const int W = w.options.camera.width_px, H = w.options.camera.height_px;
  const mjrRect viewport{0, 0, W, H};
  const std::size_t n = static_cast<std::size_t>(W) * H;
  std::vector<unsigned char> rgb(3 * n);
  std::vector<float> depth(n);
  StereoFrame f;
  f.robot_pose = w.pose;
  f.T_world_left_camera = CameraPose(w.d, w.cam_left);
  f.T_world_right_camera = CameraPose(w.d, w.cam_right);

  // Segmentation of the left camera, decoded before the next mjv_updateScene.
  w.Render(w.cam_left, /*segment=*/true);
  mjr_readPixels(rgb.data(), nullptr, viewport, &w.con);
  std::vector<int> seg_class(w.scn.ngeom + 1, kOther), seg_geom(w.scn.ngeom + 1, -1);
  seg_class[0] = kNone;
  for (int i = 0; i < w.scn.ngeom; ++i) {
    const mjvGeom& g = w.scn.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < w.m->ngeom) {
      seg_class[i + 1] = w.geom_class[g.objid];
      seg_geom[i + 1] = g.objid;
    }
  }
  f.object_ids.create(H, W, CV_32S);
  f.geom_ids.create(H, W, CV_32S);
  for (int r = 0; r < H; ++r) {
    const unsigned char* src = rgb.data() + static_cast<std::size_t>(H - 1 - r) * W * 3;
    int* dst = f.object_ids.ptr<int>(r);
    int* geom = f.geom_ids.ptr<int>(r);
    for (int c = 0; c < W; ++c) {
      const int id = src[3 * c] | (src[3 * c + 1] << 8) | (src[3 * c + 2] << 16);
      const bool known = id < static_cast<int>(seg_class.size());
      dst[c] = known ? seg_class[id] : kOther;
      geom[c] = known ? seg_geom[id] : -1;
    }
  }

  // Left colour and depth.
  w.Render(w.cam_left, /*segment=*/false);
  mjr_readPixels(rgb.data(), depth.data(), viewport, &w.con);
  f.left_bgr = ToBgr(rgb, W, H);
  const double extent = w.m->stat.extent;
  const double znear = w.m->vis.map.znear * extent, zfar = w.m->vis.map.zfar * extent;
  f.depth_m.create(H, W, CV_32F);
  for (int r = 0; r < H; ++r) {
    const float* src = depth.data() + static_cast<std::size_t>(H - 1 - r) * W;
    float* dst = f.depth_m.ptr<float>(r);
    const int* ids = f.object_ids.ptr<int>(r);
    for (int c = 0; c < W; ++c) {
      const double dz = src[c];
      dst[c] = ids[c] == kNone || dz >= 1.0
                   ? std::numeric_limits<float>::infinity()
                   : static_cast<float>(znear * zfar / (zfar - dz * (zfar - znear)));
    }
  }

  // Right colour.
  w.Render(w.cam_right, /*segment=*/false);
  mjr_readPixels(rgb.data(), nullptr, viewport, &w.con);
  f.right_bgr = ToBgr(rgb, W, H);

  // Visible features.
  const int nf = static_cast<int>(w.features.size());
  std::vector<int> area(nf, 0);
  std::vector<cv::Point> lo(nf, cv::Point(W, H)), hi(nf, cv::Point(-1, -1));
  for (int r = 0; r < H; ++r) {
    const int* ids = f.object_ids.ptr<int>(r);
    for (int c = 0; c < W; ++c) {
      const int id = ids[c];
      if (id < 0) continue;
      ++area[id];
      lo[id].x = std::min(lo[id].x, c), lo[id].y = std::min(lo[id].y, r);
      hi[id].x = std::max(hi[id].x, c), hi[id].y = std::max(hi[id].y, r);
    }
  }
  const Eigen::Isometry3d T_cam_world = f.T_world_left_camera.inverse();
  const CameraIntrinsics k = w.options.camera.Intrinsics();
  for (int i = 0; i < nf; ++i) {
    if (area[i] == 0) continue;
    VisibleObject v;
    v.feature_index = i;
    v.pixel_area = area[i];
    v.bbox_px = cv::Rect(lo[i], hi[i] + cv::Point(1, 1));
    v.depth_m = (T_cam_world * w.features[i].position_world).z();
    // Project the corners of the feature's geom boxes.
    int corners = 0, in_front = 0, inside = 0;
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (int g = 0; g < w.m->ngeom; ++g) {
      if (w.geom_class[g] != i) continue;
      Eigen::Matrix3d R;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R(a, b) = w.d->geom_xmat[9 * g + 3 * a + b];
      const Eigen::Vector3d p(w.d->geom_xpos[3 * g], w.d->geom_xpos[3 * g + 1],
                              w.d->geom_xpos[3 * g + 2]);
      const LocalBox& box = w.geom_box[g];
      for (int s = 0; s < 8; ++s) {
        const Eigen::Vector3d local =
            box.center + Eigen::Vector3d((s & 1) ? box.half.x() : -box.half.x(),
                                         (s & 2) ? box.half.y() : -box.half.y(),
                                         (s & 4) ? box.half.z() : -box.half.z());
        const Eigen::Vector3d pc = T_cam_world * (p + R * local);
        ++corners;
        if (pc.z() <= 1e-6) continue;
        ++in_front;
        const double u = k.fx * pc.x() / pc.z() + k.cx, vv = k.fy * pc.y() / pc.z() + k.cy;
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, vv), v1 = std::max(v1, vv);
        if (u >= -0.5 && u <= W - 0.5 && vv >= -0.5 && vv <= H - 0.5) ++inside;
      }
    }
    if (corners > 0 && in_front == corners) {
      const double full = BoxArea(u0, u1, v0, v1);
      const double clipped = BoxArea(std::max(u0, -0.5), std::min(u1, W - 0.5), std::max(v0, -0.5),
                                     std::min(v1, H - 0.5));
      v.in_image_fraction = full > 1e-12 ? clipped / full : (inside > 0 ? 1.0 : 0.0);
    } else if (corners > 0) {
      v.in_image_fraction = static_cast<double>(inside) / corners;
    }
    f.visible.push_back(v);
  }
  return f;
}

}  // namespace salsa::sim
