// SceneXml(): the MJCF text of a generated apartment, meeting the scene
// contract (docs/DESIGN.md "Scene files").
#include <fmt/format.h>

#include <sstream>

#include "sim/apartment/apartment.h"
#include "sim/apartment/image_pool.h"

namespace salsa::sim::apartment {
namespace {

std::string V(double v) {
  std::string s = fmt::format("{:.4f}", v);
  if (s == "-0.0000") s = "0.0000";
  return s;
}
std::string V3(const std::array<double, 3>& a) {
  return V(a[0]) + " " + V(a[1]) + " " + V(a[2]);
}

void WriteGeoms(std::ostringstream& x, const Object& o, const std::string& indent) {
  int k = 0;
  for (const Geom& g : o.geoms) {
    x << indent << "<geom name=\"" << o.name << "_g" << k++ << "\" type=\"" << g.type << "\" pos=\""
      << V3(g.pos) << "\" size=\"";
    if (g.type == "cylinder")
      x << V(g.size[0]) << " " << V(g.size[1]);
    else if (g.type == "sphere")
      x << V(g.size[0]);
    else
      x << V3(g.size);
    x << "\" material=\"" << g.material << "\"";
    if (!g.rgba.empty()) x << " rgba=\"" << g.rgba << "\"";
    x << "/>\n";
  }
}

}  // namespace

std::string SceneXml(const Apartment& a) {
  const Layout& l = a.layout;
  std::ostringstream x;
  x << "<!-- A generated apartment: salsa generate --seed " << a.options.seed << " (generator "
    << kGeneratorVersion << ", draw " << a.attempt << ", sub-seed " << a.sub_seed << ").\n"
    << "     " << l.rooms.size() << " rooms in " << V(l.width_m) << " x " << V(l.height_m)
    << " m, world frame x, y in [0, W] x [0, H], z up; outer walls lie outside.\n"
    << "     Every visual feature is a body named feature_<name> with its frame at the object's "
       "visual centre;\n"
    << "     every solid is a box, cylinder or ellipsoid, never a plane. generate.json lists every "
       "object. -->\n";
  x << "<mujoco model=\"apartment_" << a.options.seed << "\">\n  <compiler angle=\"radian\"/>\n";
  x << "  <!-- Pinned like the shipped scene: near 0.05 m, far 30 m whatever the size. -->\n";
  x << "  <statistic extent=\"10\" center=\"" << V(l.width_m / 2) << " " << V(l.height_m / 2)
    << " 1.2500\"/>\n";
  x << "  <visual>\n    <global offwidth=\"640\" offheight=\"480\" fovy=\"60\"/>\n"
    << "    <map znear=\"0.005\" zfar=\"3\"/>\n    <quality shadowsize=\"0\" offsamples=\"0\"/>\n"
    << "    <headlight ambient=\"" << V(a.head_ambient) << " " << V(a.head_ambient) << " "
    << V(a.head_ambient) << "\" diffuse=\"" << V(a.head_diffuse) << " " << V(a.head_diffuse) << " "
    << V(a.head_diffuse) << "\" specular=\"0 0 0\"/>\n  </visual>\n";
  x << "  <default>\n    <geom type=\"box\"/>\n    <material specular=\"0.05\" shininess=\"0.1\" "
       "reflectance=\"0\"/>\n"
    << "    <light castshadow=\"false\" specular=\"0 0 0\"/>\n  </default>\n";
  x << "  <asset>\n";
  for (const Texture& t : a.textures) {
    x << "    <texture name=\"" << t.name << "\" type=\"2d\" file=\"assets/" << t.name
      << ".png\"/>\n";
  }
  for (const Material& m : a.materials) {
    x << "    <material name=\"" << m.name << "\" rgba=\"" << V(m.rgba[0]) << " " << V(m.rgba[1])
      << " " << V(m.rgba[2]) << " " << V(m.rgba[3]) << "\"";
    if (!m.texture.empty()) {
      x << " texture=\"" << m.texture << "\" texrepeat=\"" << V(m.texrepeat) << " "
        << V(m.texrepeat) << "\" texuniform=\"" << (m.texuniform ? "true" : "false") << "\"";
    }
    if (m.emission > 0) x << " emission=\"" << V(m.emission) << "\"";
    x << "/>\n";
  }
  x << "  </asset>\n  <worldbody>\n";
  int k = 0;
  for (const Light& li : a.lights) {
    x << "    <light name=\"light_" << k++ << "\" directional=\"true\" pos=\"" << V3(li.pos)
      << "\" dir=\"" << V3(li.dir) << "\" diffuse=\"" << V3(li.diffuse) << "\"/>  <!-- "
      << static_cast<int>(li.kelvin) << " K -->\n";
  }
  const double W = l.width_m, H = l.height_m;
  x << "    <light name=\"light_bounce\" directional=\"true\" pos=\"" << V(W / 2) << " " << V(H / 2)
    << " 0.1000\" dir=\"0.1000 0.2000 1.0000\" diffuse=\"" << V(a.bounce) << " " << V(a.bounce)
    << " " << V(a.bounce) << "\"/>  <!-- from below, for the ceiling -->\n";
  x << "    <geom name=\"floor\" pos=\"" << V(W / 2) << " " << V(H / 2) << " -0.0500\" size=\""
    << V(W / 2 + 0.2) << " " << V(H / 2 + 0.2) << " 0.0500\" material=\"mat_floor\"/>\n";
  x << "    <geom name=\"ceiling\" pos=\"" << V(W / 2) << " " << V(H / 2) << " 2.5500\" size=\""
    << V(W / 2 + 0.2) << " " << V(H / 2 + 0.2) << " 0.0500\" material=\"mat_ceiling\"/>\n";
  for (const WallBox& w : l.walls) {
    const bool outer = w.box.hi[0] <= 1e-9 || w.box.lo[0] >= W - 1e-9 || w.box.hi[1] <= 1e-9 ||
                       w.box.lo[1] >= H - 1e-9;
    x << "    <geom name=\"" << w.name << "\" pos=\"" << V(w.box.Centre(0)) << " "
      << V(w.box.Centre(1)) << " " << V(w.box.Centre(2)) << "\" size=\"" << V(w.box.Half(0)) << " "
      << V(w.box.Half(1)) << " " << V(w.box.Half(2)) << "\" material=\""
      << (outer ? std::string("mat_wall_outer") : "mat_wall_" + std::to_string(w.room)) << "\"/>\n";
  }
  for (const Object& o : a.objects) {
    x << "    <body name=\"" << o.name << "\"";
    if (o.feature) {
      x << " pos=\"" << V3(o.pos) << "\" xyaxes=\"" << V3(o.xaxis) << " " << V3(o.yaxis) << "\"";
    }
    x << ">  <!-- " << o.kind << ", " << l.rooms[o.room].name;
    if (o.image >= 0) x << ", " << ImagePool()[o.image].id;
    x << " -->\n";
    WriteGeoms(x, o, "      ");
    x << "    </body>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace salsa::sim::apartment
