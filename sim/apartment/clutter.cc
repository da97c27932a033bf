#include "sim/apartment/clutter.h"

namespace salsa::sim::apartment {

bool Sofa(Placer& p, int room) {
  const double w = p.rng().Uniform(1.6, 2.2);
  return p.PlaceOnWall(room, "sofa", w, 0.85, 0.85, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.85, 0.1, 0.45), "mat_fabric"));
    o->geoms.push_back(
        BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.22, 0.45, 0.85), "mat_fabric"));
    for (double s : {-1.0, 1.0})
      o->geoms.push_back(
          BoxGeom(f.Region(u + s * w / 2 - (s > 0 ? 0.18 : 0), u + s * w / 2 + (s < 0 ? 0.18 : 0),
                           0.22, 0.85, 0.45, 0.62),
                  "mat_fabric"));
    for (double s : {-1.0, 1.0})
      for (double d : {0.05, 0.8})
        o->geoms.push_back(
            BoxGeom(f.Region(u + s * (w / 2 - 0.06) - 0.03, u + s * (w / 2 - 0.06) + 0.03, d - 0.03,
                             d + 0.03, 0.0, 0.1),
                    "mat_wood_dark"));
  });
}

bool Cabinet(Placer& p, int room) {
  const double w = p.rng().Uniform(0.8, 1.6), h = p.rng().Uniform(0.8, 1.0);
  return p.PlaceOnWall(room, "cabinet", w, 0.45, h, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(
        BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.43, 0.0, h - 0.03), "mat_cabinet"));
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.45, h - 0.03, h), "mat_wood"));
  });
}

bool Wardrobe(Placer& p, int room) {
  const double w = p.rng().Uniform(1.0, 1.6);
  return p.PlaceOnWall(room, "wardrobe", w, 0.6, 2.0, [&](const WallFrame& f, double u, Object* o) {
    o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.6, 0.0, 2.0), "mat_wood"));
    o->geoms.push_back(
        BoxGeom(f.Region(u - 0.01, u + 0.01, 0.6, 0.605, 0.05, 1.95), "mat_wood_dark"));
  });
}

bool Tv(Placer& p, int room) {
  const double w = p.rng().Uniform(1.2, 1.6), sw = p.rng().Uniform(0.9, 1.15),
               sh = p.rng().Uniform(0.55, 0.68);
  return p.PlaceOnWall(
      room, "tv", w, 0.4, 0.55 + sh + 0.05, [&](const WallFrame& f, double u, Object* o) {
        o->geoms.push_back(BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.4, 0.0, 0.5), "mat_wood"));
        o->geoms.push_back(
            BoxGeom(f.Region(u - 0.12, u + 0.12, 0.1, 0.25, 0.5, 0.56), "mat_black"));
        o->geoms.push_back(
            BoxGeom(f.Region(u - sw / 2, u + sw / 2, 0.15, 0.2, 0.56, 0.56 + sh), "mat_black"));
      });
}

namespace {

void TableGeoms(const Box& whole, double top, Object* o) {
  const double x0 = whole.lo[0], x1 = whole.hi[0], y0 = whole.lo[1], y1 = whole.hi[1];
  o->geoms.push_back(BoxGeom(Box{{x0, y0, top - 0.04}, {x1, y1, top}}, "mat_wood"));
  for (double x : {x0 + 0.05, x1 - 0.05})
    for (double y : {y0 + 0.05, y1 - 0.05})
      o->geoms.push_back(
          BoxGeom(Box::FromCentre(x, y, (top - 0.04) / 2, 0.025, 0.025, (top - 0.04) / 2),
                  "mat_wood_dark"));
}

}  // namespace

bool DiningTable(Placer& p, int room) {
  const double w = p.rng().Uniform(1.1, 1.5), d = p.rng().Uniform(0.75, 0.9);
  // The chairs stand inside the footprint's margin (0.5 m each long side).
  return p.PlaceInRoom(
      room, "dining_table", w, d + 1.0, 0.95, [&](const Box& whole, bool turn, Object* o) {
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
              o->geoms.push_back(
                  BoxGeom(Box::FromCentre(c[0] + a, c[1] + b, 0.205, 0.018, 0.018, 0.205),
                          "mat_wood_dark"));
          std::array<double, 3> bc = c;
          bc[across] += side * 0.19;
          std::array<double, 3> half{0.2, 0.2, 0.22};
          half[across] = 0.02;
          o->geoms.push_back(
              BoxGeom(Box::FromCentre(bc[0], bc[1], 0.69, half[0], half[1], half[2]), "mat_wood"));
        }
      });
}

bool CoffeeTable(Placer& p, int room) {
  const double w = p.rng().Uniform(0.8, 1.1), d = p.rng().Uniform(0.45, 0.6);
  return p.PlaceInRoom(room, "coffee_table", w, d, 0.42,
                       [&](const Box& whole, bool, Object* o) { TableGeoms(whole, 0.42, o); });
}

bool Plant(Placer& p, int room) {
  const double r = p.rng().Uniform(0.14, 0.2), fr = p.rng().Uniform(0.25, 0.35),
               fh = p.rng().Uniform(0.35, 0.6);
  return p.PlaceInRoom(
      room, "plant", 2 * fr, 2 * fr, 0.4 + 2 * fh, [&](const Box& whole, bool, Object* o) {
        const double cx = whole.Centre(0), cy = whole.Centre(1);
        o->geoms.push_back({"cylinder", {cx, cy, 0.2}, {r, 0.2, 0}, "mat_pot", ""});
        o->geoms.push_back({"ellipsoid", {cx, cy, 0.4 + fh}, {fr, fr, fh}, "mat_leaf", ""});
      });
}

bool WallpaperPanel(Placer& p, int room, int variant) {
  const double w = p.rng().Uniform(1.0, 2.0), h = p.rng().Uniform(1.2, 1.9);
  const std::string tex = "wallpaper_" + std::to_string(variant);
  const bool ok = p.PlaceOnWall(
      room, "wallpaper_panel", w, 0.012, 0.3 + h,
      [&](const WallFrame& f, double u, Object* o) {
        o->geoms.push_back(
            BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.012, 0.3, 0.3 + h), "mat_" + tex));
        o->texture = "tex_" + tex;
      },
      0.1);
  if (ok) {
    Apartment& a = p.apt();
    a.textures.push_back(
        {"tex_" + tex, "procedural/wallpaper_" + std::to_string(variant % 2), {256, 256}, {}});
    a.materials.push_back(Material::Textured("mat_" + tex, "tex_" + tex, 4, true));
  }
  return ok;
}

bool FloorTiles(Placer& p, int room, int variant) {
  const double w = p.rng().Uniform(1.4, 2.4), d = p.rng().Uniform(1.4, 2.4);
  const std::string tex = "tiles_" + std::to_string(variant);
  const bool ok =
      p.PlaceInRoom(room, "floor_tiles", w, d, 0.004, [&](const Box& whole, bool, Object* o) {
        o->geoms.push_back(BoxGeom(whole, "mat_" + tex));
        o->texture = "tex_" + tex;
      });
  if (ok) {
    Apartment& a = p.apt();
    a.textures.push_back(
        {"tex_" + tex, "procedural/tiles_" + std::to_string(variant % 2), {256, 256}, {}});
    a.materials.push_back(Material::Textured("mat_" + tex, "tex_" + tex, 1.25, true));
  }
  return ok;
}

bool Window(Placer& p, int room) {
  const double w = p.rng().Uniform(0.9, 1.6), h = p.rng().Uniform(0.9, 1.3), zc = 1.45;
  return p.PlaceOnWall(
      room, "window", w + 0.1, 0.03, zc + h / 2 + 0.05,
      [&](const WallFrame& f, double u, Object* o) {
        o->geoms.push_back(BoxGeom(
            f.Region(u - w / 2, u + w / 2, 0.0, 0.02, zc - h / 2, zc + h / 2), "mat_window"));
        const double e = w / 2 + 0.05;
        o->geoms.push_back(BoxGeom(f.Region(u - e, u + e, 0.0, 0.03, zc - h / 2 - 0.05, zc - h / 2),
                                   "mat_cabinet"));
        o->geoms.push_back(BoxGeom(f.Region(u - e, u + e, 0.0, 0.03, zc + h / 2, zc + h / 2 + 0.05),
                                   "mat_cabinet"));
        o->geoms.push_back(
            BoxGeom(f.Region(u - e, u - w / 2, 0.0, 0.03, zc - h / 2, zc + h / 2), "mat_cabinet"));
        o->geoms.push_back(
            BoxGeom(f.Region(u + w / 2, u + e, 0.0, 0.03, zc - h / 2, zc + h / 2), "mat_cabinet"));
      },
      0.1);
}

bool Panel(Placer& p, int room) {
  Rng& rng = p.rng();
  const double w = rng.Uniform(0.5, 1.1), h = rng.Uniform(0.4, 0.9), zc = rng.Uniform(1.1, 1.6);
  const auto c = RandomHsv(rng, 0, 360, 0.4, 0.9, 0.4, 0.9);
  return p.PlaceOnWall(
      room, "panel", w, 0.015, zc + h / 2, [&](const WallFrame& f, double u, Object* o) {
        o->geoms.push_back(
            BoxGeom(f.Region(u - w / 2, u + w / 2, 0.0, 0.015, zc - h / 2, zc + h / 2), "mat_book",
                    Rgb(c[0], c[1], c[2])));
      });
}

// Draws `n` pool images without replacement from `from`.
}  // namespace salsa::sim::apartment
