// The generator in process: determinism, layouts, placement, the path and the
// option checks. The world-loaded checks (MuJoCo, the path check, rendering)
// are in tests/harness/generate_test.cc.
#include <gtest/gtest.h>

#include <set>

#include "sim/apartment/apartment.h"
#include "sim/apartment/furnish.h"
#include "sim/apartment/image_pool.h"
#include "sim/apartment/layout.h"
#include "sim/apartment/plan.h"
#include "sim/errors.h"

namespace salsa::sim::apartment {
namespace {

GenerateOptions Seed(std::uint64_t seed) {
  GenerateOptions o;
  o.seed = seed;
  return o;
}

TEST(ApartmentTest, SameSeedSameSceneAndPixels) {
  const Apartment a = Generate(Seed(7)), b = Generate(Seed(7));
  EXPECT_EQ(SceneXml(a), SceneXml(b));
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (std::size_t i = 0; i < a.textures.size(); ++i) {
    ASSERT_EQ(a.textures[i].image.size(), b.textures[i].image.size());
    EXPECT_EQ(cv::norm(a.textures[i].image, b.textures[i].image, cv::NORM_INF), 0.0)
        << a.textures[i].name;
  }
}

TEST(ApartmentTest, TwoSeedsDifferentLayouts) {
  const Apartment a = Generate(Seed(1)), b = Generate(Seed(2));
  EXPECT_NE(SceneXml(a), SceneXml(b));
  const bool same_size =
      a.layout.width_m == b.layout.width_m && a.layout.height_m == b.layout.height_m;
  const bool same_doors = a.layout.doors.size() == b.layout.doors.size() &&
                          a.layout.doors.front().centre == b.layout.doors.front().centre;
  EXPECT_FALSE(same_size && same_doors);
}

TEST(ApartmentTest, LayoutsAreConnectedWithACycleFromThreeRooms) {
  for (int rooms = 2; rooms <= 6; ++rooms) {
    int drawn = 0;
    for (std::uint64_t s = 0; s < 60; ++s) {
      Rng rng(s * 7919 + rooms);
      const auto l = DrawLayout(rng, 8 + (s % 7), 14 - (s % 5), rooms, 0.9, 1.5);
      if (!l) continue;
      ++drawn;
      ASSERT_EQ(static_cast<int>(l->rooms.size()), rooms);
      EXPECT_TRUE(DoorsConnect(*l)) << "rooms " << rooms << " seed " << s;
      EXPECT_GE(static_cast<int>(l->doors.size()), rooms - 1 + (rooms >= 3 ? 1 : 0));
      for (const Door& d : l->doors) {
        EXPECT_GE(d.width, 0.9 - 1e-9);
        EXPECT_LE(d.width, 1.5 + 1e-9);
      }
      // Rooms tile the rectangle.
      double area = 0;
      for (const Room& r : l->rooms) area += r.cell.Width() * r.cell.Height();
      EXPECT_NEAR(area, l->width_m * l->height_m, 1e-6);
    }
    EXPECT_GT(drawn, 40) << "rooms " << rooms;
  }
}

TEST(ApartmentTest, ObjectsDoNotIntersectAndStayInTheirRooms) {
  for (std::uint64_t s = 100; s < 110; ++s) {
    const Apartment a = Generate(Seed(s));
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const Object& o = a.objects[i];
      const Rect& in = a.layout.rooms[o.room].interior;
      EXPECT_GE(o.bounds.lo[0], in.x0 - 1e-6) << o.name;
      EXPECT_LE(o.bounds.hi[0], in.x1 + 1e-6) << o.name;
      EXPECT_GE(o.bounds.lo[1], in.y0 - 1e-6) << o.name;
      EXPECT_LE(o.bounds.hi[1], in.y1 + 1e-6) << o.name;
      for (std::size_t j = i + 1; j < a.objects.size(); ++j) {
        EXPECT_FALSE(o.bounds.Overlaps(a.objects[j].bounds))
            << "seed " << s << ": " << o.name << " and " << a.objects[j].name;
      }
      for (const Box& k : DoorKeepOuts(a.layout))
        EXPECT_FALSE(o.bounds.Overlaps(k)) << o.name << " blocks a doorway";
    }
  }
}

TEST(ApartmentTest, WhatAnApartmentHolds) {
  std::set<std::string> kinds;
  for (std::uint64_t s = 1000; s < 1010; ++s) {
    const Apartment a = Generate(Seed(s));
    int posters = 0, fridges = 0, books = 0, well_seen = 0;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const Object& o = a.objects[i];
      kinds.insert(o.kind);
      posters += o.kind == "poster";
      fridges += o.kind == "fridge";
      books += o.kind == "books";
      EXPECT_EQ(o.feature, o.kind == "poster" || o.kind == "fridge" || o.kind == "books") << o.name;
      EXPECT_EQ(o.feature, o.name.rfind("feature_", 0) == 0) << o.name;
      if (o.feature) {
        EXPECT_GE(a.visibility[i].frames, 3) << o.name;
        well_seen += a.visibility[i].frames >= 10;
      }
      if (o.kind == "poster") {
        EXPECT_GE(o.pos[2], 1.1 - 1e-9);
        EXPECT_LE(o.pos[2], 1.7 + 1e-9);
        EXPECT_GE(o.width_m, 0.3 - 1e-9);
        EXPECT_LE(o.width_m, 1.2 + 1e-9);
      }
    }
    EXPECT_GE(posters, 6) << "seed " << s;
    EXPECT_LE(posters, 14) << "seed " << s;
    EXPECT_LE(fridges, 1);
    EXPECT_LE(books, 1);
    EXPECT_GE(well_seen, 5) << "seed " << s;
    EXPECT_GE(a.layout.width_m, 8.0);
    EXPECT_LE(a.layout.width_m, 14.0);
    EXPECT_GE(a.lights.size(), 1u);
    EXPECT_LE(a.lights.size(), 3u);
    EXPECT_GE(a.path_length_m, 20.0);
    EXPECT_LE(a.path_length_m, 45.0);
    // The loop visits every room and comes back to the start before facing it again.
    EXPECT_EQ(std::set<int>(a.tour.begin(), a.tour.end()).size(), a.layout.rooms.size());
    ASSERT_GE(a.path.size(), 2u);
    const auto& last = a.path[a.path.size() - 2];
    EXPECT_NEAR(std::hypot(last.x_m - a.start.x_m, last.y_m - a.start.y_m), 0.0, 1e-9);
    EXPECT_GE(a.cycle.size(), 3u);
  }
  for (const char* k : {"sofa", "tv", "cabinet", "dining_table", "plant", "wallpaper_panel",
                        "floor_tiles", "window", "panel"}) {
    EXPECT_TRUE(kinds.count(k)) << "no " << k << " in ten apartments";
  }
}

TEST(ApartmentTest, PathKeepsItsClearanceOnThePlanGrid) {
  for (std::uint64_t s = 200; s < 210; ++s) {
    const Apartment a = Generate(Seed(s));
    const ClearanceMap m(a);
    double x = a.start.x_m, y = a.start.y_m;
    for (const Waypoint& w : a.path) {
      EXPECT_TRUE(m.SegmentClear(x, y, w.x_m, w.y_m, kRobotRadiusM + 0.05))
          << "seed " << s << " segment to (" << w.x_m << ", " << w.y_m << ")";
      x = w.x_m, y = w.y_m;
    }
  }
}

TEST(ApartmentTest, AliasingPutsOneImageInTwoRooms) {
  GenerateOptions o = Seed(1003);
  o.aliasing = true;
  const Apartment a = Generate(o);
  int pairs = 0;
  for (const Object& p : a.objects)
    for (const Object& q : a.objects)
      pairs += &p < &q && p.kind == "poster" && q.kind == "poster" && p.image == q.image &&
               p.room != q.room;
  EXPECT_EQ(pairs, 1);
  // Off by default: every poster image differs.
  const Apartment b = Generate(Seed(1003));
  std::set<int> images;
  int n = 0;
  for (const Object& p : b.objects) {
    if (p.kind != "poster") continue;
    images.insert(p.image);
    ++n;
  }
  EXPECT_EQ(static_cast<int>(images.size()), n);
}

TEST(ApartmentTest, ThePoolHasSixtyImagesOfEveryHardKind) {
  const auto& pool = ImagePool();
  int real = 0;
  std::set<std::string> tags, ids;
  for (const PoolImage& p : pool) {
    real += p.Real();
    ids.insert(p.id);
    for (const char* t : {"dark", "low_texture", "repetitive", "busy"}) {
      if (p.tags.find(t) != std::string::npos) tags.insert(t);
    }
    EXPECT_FALSE(p.licence.empty()) << p.id;
    if (p.Real()) {
      EXPECT_FALSE(p.package.empty());
    }
  }
  EXPECT_GE(pool.size(), 60u);
  EXPECT_GE(real, 30);
  EXPECT_EQ(ids.size(), pool.size());
  EXPECT_EQ(tags.size(), 4u);
}

TEST(ApartmentTest, PhotoShareZeroNeedsNoPackage) {
  GenerateOptions o = Seed(5);
  o.photo_share = 0;
  o.image_root = "/nonexistent";
  const Apartment a = Generate(o);
  for (const Object& p : a.objects) {
    if (p.kind == "poster") {
      EXPECT_FALSE(ImagePool()[p.image].Real());
    }
  }
  o.photo_share = 0.5;
  EXPECT_THROW(Generate(o), EnvironmentError);
}

TEST(ApartmentTest, OptionsOutOfRangeNameTheirKey) {
  for (const auto& info : GenerateOptionTable()) {
    if (info.key == "aliasing") continue;
    GenerateOptions o;
    SetGenerateOption(&o, info.key, "-5");
    const auto e = o.Validate();
    ASSERT_TRUE(e.has_value()) << info.key;
    EXPECT_NE(e->find(info.key), std::string::npos) << *e;
  }
  GenerateOptions o;
  EXPECT_THROW(SetGenerateOption(&o, "posters", "3"), InputError);
  EXPECT_THROW(SetGenerateOption(&o, "posters_max", "many"), InputError);
  EXPECT_THROW(SetGenerateOption(&o, "aliasing", "yes"), InputError);
  o.posters_min = 9;
  o.posters_max = 8;
  EXPECT_NE(o.Validate()->find("posters_min"), std::string::npos);
  EXPECT_FALSE(GenerateOptions{}.Validate().has_value());
}

}  // namespace
}  // namespace salsa::sim::apartment
