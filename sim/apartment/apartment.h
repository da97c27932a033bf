// A generated apartment: layout, objects, materials, lights and the loop path,
// everything `salsa generate` writes (scene.xml, assets/, loop.yaml,
// generate.json) is a function of this.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/apartment/box.h"
#include "sim/apartment/generate_options.h"
#include "sim/apartment/layout.h"
#include "sim/drive.h"
#include "sim/pose.h"

namespace salsa::sim::apartment {

inline constexpr const char* kGeneratorVersion =
    "2";  // 2: counts drawn once, visibility at five points

struct Geom {
  std::string type = "box";            // box, cylinder, ellipsoid or sphere
  std::array<double, 3> pos{0, 0, 0};  // in the object's body frame
  std::array<double, 3> size{
      0, 0, 0};  // MuJoCo's size: half extents (box, ellipsoid), radius and half length (cylinder)
  std::string material;
  std::string rgba;  // optional "r g b a" overriding the material colour
};

struct Object {
  std::string name;  // the MuJoCo body: "feature_poster_3", "sofa_0", ...
  std::string kind;  // poster, fridge, books, sofa, coffee_table, dining_table, chair, cabinet,
                     // wardrobe, plant, tv, book_table, wallpaper_panel, floor_tiles, window, panel
  bool feature = false;
  int room = -1;
  std::array<double, 3> pos{0, 0, 0};    // the body frame's origin, world
  std::array<double, 3> xaxis{1, 0, 0};  // the body frame's x and y axes, world
  std::array<double, 3> yaxis{0, 1, 0};
  std::array<double, 2> facing{
      0, 0};   // outward normal (x, y) of a wall object's face; (0, 0) when none
  Box bounds;  // world box around every geom
  std::vector<Geom> geoms;
  // Posters: the pool image and its printed size; the fridge: its photo magnets.
  int image = -1;
  std::vector<int> magnet_images;
  double width_m = 0, height_m = 0;
  std::string texture;  // the texture name in the scene, when it has one
};

struct Material {
  std::string name;
  std::array<double, 4> rgba{1, 1, 1, 1};
  std::string texture;     // "" for a plain colour
  double texrepeat = 1.0;  // both directions
  bool texuniform = false;
  double emission = 0.0;

  static Material Colour(std::string name, double r, double g, double b, double emission = 0.0) {
    Material m;
    m.name = std::move(name);
    m.rgba = {r, g, b, 1};
    m.emission = emission;
    return m;
  }
  static Material Textured(std::string name, std::string texture, double texrepeat,
                           bool texuniform) {
    Material m;
    m.name = std::move(name);
    m.texture = std::move(texture);
    m.texrepeat = texrepeat;
    m.texuniform = texuniform;
    return m;
  }
};

// A texture the scene uses: written to assets/<name>.png.
struct Texture {
  std::string name;
  std::string source;  // what it is drawn from: a pool id, "recipe/floor_wood",
                       // "procedural/wallpaper_1", ...
  cv::Size size;
  cv::Mat3b image;  // filled by RenderTextures()
};

struct Light {
  std::array<double, 3> pos{0, 0, 0};
  std::array<double, 3> dir{0, 0, -1};
  double intensity = 0.3;
  double kelvin = 5000;
  std::array<double, 3> diffuse{0.3, 0.3, 0.3};  // intensity x the colour of `kelvin`
};

// How well a feature object can be seen from the path (ray casting against the
// generated geometry, camera defaults).
struct Visibility {
  int frames = 0;    // camera frames in which it is in view and unoccluded
  Pose2D best_view;  // the robot pose from which it is seen nearest the image centre
};

struct Apartment {
  GenerateOptions options;
  int attempt = 0;                      // 0-based: how many draws were rejected before this one
  std::uint64_t sub_seed = 0;           // the seed of the accepted draw
  std::vector<std::string> rejections;  // why each earlier draw was rejected
  Layout layout;
  std::vector<std::string> room_roles;  // living, kitchen, study, bedroom, office, hall
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Object> objects;
  std::vector<Light> lights;
  double head_ambient = 0.4, head_diffuse = 0.34;
  double bounce = 0.3;     // a weak light from below, for the ceiling
  std::vector<int> cycle;  // rooms of the room graph's longest cycle (empty: none)
  std::vector<int> tour;   // rooms in the order the loop visits them
  Pose2D start;
  std::vector<Waypoint> path;  // the loop: ends at the start, then faces the start heading
  double path_length_m = 0;
  int camera_frames = 0;               // frames along the path at the default camera rate
  std::vector<Visibility> visibility;  // per object (features only; frames 0 for others)
};

// Draws apartments from the options until one passes every check (path planned,
// length in range, enough features in view), and renders its textures. Throws
// InputError for invalid options or when max_attempts draws all fail;
// EnvironmentError when an image package is missing.
Apartment Generate(const GenerateOptions& options);

// The scene file (MJCF): textures referenced as assets/<name>.png.
std::string SceneXml(const Apartment& apartment);

}  // namespace salsa::sim::apartment
