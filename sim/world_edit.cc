// World changes made mid-run by faults: light intensity and moved feature bodies.
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "sim/world.h"
#include "sim/world_impl.h"

namespace salsa::sim {

void World::SetLightScale(double factor) {
  if (!(factor >= 0.0 && factor <= 2.0))
    throw std::invalid_argument("SetLightScale: factor must be in [0, 2]");
  Impl& w = *impl_;
  mjModel* m = w.m;
  if (w.light_base.empty()) {
    for (int i = 0; i < 3 * m->nlight; ++i) w.light_base.push_back(m->light_ambient[i]);
    for (int i = 0; i < 3 * m->nlight; ++i) w.light_base.push_back(m->light_diffuse[i]);
    for (int i = 0; i < 3 * m->nlight; ++i) w.light_base.push_back(m->light_specular[i]);
    for (int i = 0; i < 3; ++i) w.light_base.push_back(m->vis.headlight.ambient[i]);
    for (int i = 0; i < 3; ++i) w.light_base.push_back(m->vis.headlight.diffuse[i]);
    for (int i = 0; i < 3; ++i) w.light_base.push_back(m->vis.headlight.specular[i]);
  }
  const float f = static_cast<float>(factor);
  const int n = 3 * m->nlight;
  for (int i = 0; i < n; ++i) {
    m->light_ambient[i] = f * w.light_base[i];
    m->light_diffuse[i] = f * w.light_base[n + i];
    m->light_specular[i] = f * w.light_base[2 * n + i];
  }
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.ambient[i] = f * w.light_base[3 * n + i];
    m->vis.headlight.diffuse[i] = f * w.light_base[3 * n + 3 + i];
    m->vis.headlight.specular[i] = f * w.light_base[3 * n + 6 + i];
  }
  w.light_scale = factor;
}

void World::MoveFeature(const std::string& body_name, double dx_m, double dy_m) {
  Impl& w = *impl_;
  FeatureObject* feature = nullptr;
  for (auto& f : w.features)
    if (f.body_name == body_name) feature = &f;
  if (!feature) throw std::invalid_argument("MoveFeature: no feature body '" + body_name + "'");
  const int b = feature->body_id;
  // The shift in the parent's frame: body_pos is relative to the parent body.
  const int parent = w.m->body_parentid[b];
  const double* R = w.d->xmat + 9 * parent;  // row-major, R_world_parent
  const double d[3] = {dx_m, dy_m, 0.0};
  for (int r = 0; r < 3; ++r) {
    w.m->body_pos[3 * b + r] += R[0 + r] * d[0] + R[3 + r] * d[1] + R[6 + r] * d[2];
  }
  mj_kinematics(w.m, w.d);
  mj_camlight(w.m, w.d);
  for (auto& f : w.features) {
    f.position_world = Eigen::Vector3d(w.d->xpos[3 * f.body_id], w.d->xpos[3 * f.body_id + 1],
                                       w.d->xpos[3 * f.body_id + 2]);
  }
  w.BuildGeometry();  // the cross-sections the laser plane and the clearance checks use
}

}  // namespace salsa::sim
