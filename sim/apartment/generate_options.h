// What `salsa generate` may vary, with its defaults: one field per family of
// choice. `--set key=value` names a field by the key in the table below
// (GenerateOptionTable), which also gives its range and meaning for --help.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace salsa::sim::apartment {

struct GenerateOptions {
  std::uint64_t seed = 0;        // the apartment's seed (train: 0-999, test: 1000-1049)
  int rooms = 3;                 // rooms, [2, 6]
  double width_m = 0.0;          // outer size along x, metres, [6, 20]; 0: drawn from size range
  double height_m = 0.0;         // outer size along y, metres, [6, 20]; 0: drawn from size range
  double size_min_m = 8.0;       // drawn side length, lower end, metres, [6, 20]
  double size_max_m = 14.0;      // drawn side length, upper end, metres, [6, 20], >= size_min_m
  double door_min_m = 0.9;       // doorway width, lower end, metres, [0.8, 2]
  double door_max_m = 1.5;       // doorway width, upper end, metres, [0.8, 2], >= door_min_m
  int posters_min = 6;           // posters per apartment, lower end, [1, 40]
  int posters_max = 14;          // posters per apartment, upper end, [1, 40], >= posters_min
  double poster_z_min_m = 1.1;   // poster centre height, lower end, metres, [0.5, 2.2]
  double poster_z_max_m = 1.7;   // poster centre height, upper end, metres, [0.5, 2.2]
  double poster_w_min_m = 0.3;   // poster width, lower end, metres, [0.1, 2]
  double poster_w_max_m = 1.2;   // poster width, upper end, metres, [0.1, 2]
  double photo_share = 0.5;      // share of posters that are photographs or artworks, [0, 1]
  double clutter_density = 1.0;  // clutter pieces per room relative to the default, [0, 3]
  int lights_min = 1;            // directional lights, lower end, [1, 3]
  int lights_max = 3;            // directional lights, upper end, [1, 3]
  double light_min = 0.18;       // light diffuse intensity, lower end, [0, 1]
  double light_max = 0.40;       // light diffuse intensity, upper end, [0, 1]
  double kelvin_min = 2700.0;    // light colour temperature, lower end, kelvin, [1500, 12000]
  double kelvin_max = 6500.0;    // light colour temperature, upper end, kelvin, [1500, 12000]
  bool aliasing = false;         // two identical posters in different rooms
  double path_min_m = 20.0;      // loop length, lower end, metres, [5, 200]
  double path_max_m = 45.0;      // loop length, upper end, metres, [5, 200]
  int max_attempts = 40;         // redraws before giving up, [1, 1000]
  std::string image_root = "/usr/share";  // where Debian installs the image packages

  // nullopt when valid, else "key must be in [lo, hi], got v" naming the --set key.
  std::optional<std::string> Validate() const;
};

// One --set key: its name, its default (as text) and what it means, with the range.
struct GenerateOptionInfo {
  std::string key;
  std::string default_text;
  std::string meaning;
};
std::vector<GenerateOptionInfo> GenerateOptionTable();

// Applies `key=value` (value as typed); throws InputError naming the key when
// the key is unknown or the value is not of the key's type. Ranges are checked
// by Validate().
void SetGenerateOption(GenerateOptions* options, const std::string& key, const std::string& value);

}  // namespace salsa::sim::apartment
