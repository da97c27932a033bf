#include "sim/apartment/generate_options.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "sim/errors.h"

namespace salsa::sim::apartment {
namespace {

struct Field {
  const char* key;
  const char* meaning;
  std::function<std::string(const GenerateOptions&)> get;
  std::function<bool(GenerateOptions*, const std::string&)> set;  // false: not of the type
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool ParseDouble(const std::string& s, double* out) {
  try {
    std::size_t used = 0;
    const double d = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(d)) return false;
    *out = d;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool ParseInt(const std::string& s, int* out) {
  try {
    std::size_t used = 0;
    const long v = std::stol(s, &used);
    if (used != s.size() || v < -1000000 || v > 1000000) return false;
    *out = static_cast<int>(v);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Field D(const char* key, double GenerateOptions::*m, const char* meaning) {
  return {key, meaning, [m](const GenerateOptions& o) { return Num(o.*m); },
          [m](GenerateOptions* o, const std::string& v) { return ParseDouble(v, &(o->*m)); }};
}
Field I(const char* key, int GenerateOptions::*m, const char* meaning) {
  return {key, meaning, [m](const GenerateOptions& o) { return std::to_string(o.*m); },
          [m](GenerateOptions* o, const std::string& v) { return ParseInt(v, &(o->*m)); }};
}

const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      D("size_min_m", &GenerateOptions::size_min_m,
        "outer side length drawn from [size_min_m, size_max_m], m; [6, 20]"),
      D("size_max_m", &GenerateOptions::size_max_m,
        "upper end of the drawn side length, m; [6, 20]"),
      D("door_min_m", &GenerateOptions::door_min_m,
        "doorway width drawn from [door_min_m, door_max_m], m; [0.8, 2]"),
      D("door_max_m", &GenerateOptions::door_max_m, "upper end of the doorway width, m; [0.8, 2]"),
      I("posters_min", &GenerateOptions::posters_min,
        "posters per apartment drawn from [posters_min, posters_max]; [1, 40]"),
      I("posters_max", &GenerateOptions::posters_max, "upper end of the poster count; [1, 40]"),
      D("poster_z_min_m", &GenerateOptions::poster_z_min_m,
        "poster centre height drawn from [poster_z_min_m, poster_z_max_m], m; [0.5, 2.2]"),
      D("poster_z_max_m", &GenerateOptions::poster_z_max_m,
        "upper end of the poster centre height, m; [0.5, 2.2]"),
      D("poster_w_min_m", &GenerateOptions::poster_w_min_m,
        "poster width drawn from [poster_w_min_m, poster_w_max_m], m; [0.1, 2]"),
      D("poster_w_max_m", &GenerateOptions::poster_w_max_m,
        "upper end of the poster width, m; [0.1, 2]"),
      D("photo_share", &GenerateOptions::photo_share,
        "share of posters that are photographs or artworks from Debian's packages (the rest: the "
        "recipe's designs and procedural images); [0, 1]"),
      D("clutter_density", &GenerateOptions::clutter_density,
        "non-feature furniture and distractors per room, relative to the default; [0, 3]"),
      I("lights_min", &GenerateOptions::lights_min,
        "directional lights drawn from [lights_min, lights_max]; [1, 3]"),
      I("lights_max", &GenerateOptions::lights_max, "upper end of the light count; [1, 3]"),
      D("light_min", &GenerateOptions::light_min,
        "light diffuse intensity drawn from [light_min, light_max]; [0, 1]"),
      D("light_max", &GenerateOptions::light_max, "upper end of the light intensity; [0, 1]"),
      D("kelvin_min", &GenerateOptions::kelvin_min,
        "light colour temperature drawn from [kelvin_min, kelvin_max], K; [1500, 12000]"),
      D("kelvin_max", &GenerateOptions::kelvin_max,
        "upper end of the colour temperature, K; [1500, 12000]"),
      {"aliasing", "true: two identical posters in different rooms (a trap for data association)",
       [](const GenerateOptions& o) { return std::string(o.aliasing ? "true" : "false"); },
       [](GenerateOptions* o, const std::string& v) {
         if (v == "true")
           o->aliasing = true;
         else if (v == "false")
           o->aliasing = false;
         else
           return false;
         return true;
       }},
      D("path_min_m", &GenerateOptions::path_min_m,
        "the loop's length must lie in [path_min_m, path_max_m], m; [5, 200]"),
      D("path_max_m", &GenerateOptions::path_max_m, "upper end of the loop's length, m; [5, 200]"),
      I("max_attempts", &GenerateOptions::max_attempts,
        "redraws (each with a recorded sub-seed) before giving up; [1, 1000]"),
  };
  return fields;
}

std::optional<std::string> Range(const char* key, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << key << " must be in [" << lo << ", " << hi << "], got " << v;
    return s.str();
  }
  return std::nullopt;
}

std::optional<std::string> Order(const char* lo_key, double lo, const char* hi_key, double hi) {
  if (lo > hi) {
    std::ostringstream s;
    s << lo_key << " = " << lo << " must not exceed " << hi_key << " = " << hi;
    return s.str();
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> GenerateOptions::Validate() const {
  const GenerateOptions& o = *this;
  std::optional<std::string> e;
  if ((e = Range("rooms", o.rooms, 2, 6))) return e;
  if (o.width_m != 0.0 || o.height_m != 0.0) {
    if ((e = Range("size-m width", o.width_m, 6, 20))) return e;
    if ((e = Range("size-m height", o.height_m, 6, 20))) return e;
  }
  if ((e = Range("size_min_m", o.size_min_m, 6, 20)) ||
      (e = Range("size_max_m", o.size_max_m, 6, 20)) ||
      (e = Order("size_min_m", o.size_min_m, "size_max_m", o.size_max_m)))
    return e;
  if ((e = Range("door_min_m", o.door_min_m, 0.8, 2)) ||
      (e = Range("door_max_m", o.door_max_m, 0.8, 2)) ||
      (e = Order("door_min_m", o.door_min_m, "door_max_m", o.door_max_m)))
    return e;
  if ((e = Range("posters_min", o.posters_min, 1, 40)) ||
      (e = Range("posters_max", o.posters_max, 1, 40)) ||
      (e = Order("posters_min", o.posters_min, "posters_max", o.posters_max)))
    return e;
  if ((e = Range("poster_z_min_m", o.poster_z_min_m, 0.5, 2.2)) ||
      (e = Range("poster_z_max_m", o.poster_z_max_m, 0.5, 2.2)) ||
      (e = Order("poster_z_min_m", o.poster_z_min_m, "poster_z_max_m", o.poster_z_max_m)))
    return e;
  if ((e = Range("poster_w_min_m", o.poster_w_min_m, 0.1, 2)) ||
      (e = Range("poster_w_max_m", o.poster_w_max_m, 0.1, 2)) ||
      (e = Order("poster_w_min_m", o.poster_w_min_m, "poster_w_max_m", o.poster_w_max_m)))
    return e;
  if ((e = Range("photo_share", o.photo_share, 0, 1)) ||
      (e = Range("clutter_density", o.clutter_density, 0, 3)))
    return e;
  if ((e = Range("lights_min", o.lights_min, 1, 3)) ||
      (e = Range("lights_max", o.lights_max, 1, 3)) ||
      (e = Order("lights_min", o.lights_min, "lights_max", o.lights_max)))
    return e;
  if ((e = Range("light_min", o.light_min, 0, 1)) || (e = Range("light_max", o.light_max, 0, 1)) ||
      (e = Order("light_min", o.light_min, "light_max", o.light_max)))
    return e;
  if ((e = Range("kelvin_min", o.kelvin_min, 1500, 12000)) ||
      (e = Range("kelvin_max", o.kelvin_max, 1500, 12000)) ||
      (e = Order("kelvin_min", o.kelvin_min, "kelvin_max", o.kelvin_max)))
    return e;
  if ((e = Range("path_min_m", o.path_min_m, 5, 200)) ||
      (e = Range("path_max_m", o.path_max_m, 5, 200)) ||
      (e = Order("path_min_m", o.path_min_m, "path_max_m", o.path_max_m)))
    return e;
  if ((e = Range("max_attempts", o.max_attempts, 1, 1000))) return e;
  return std::nullopt;
}

std::vector<GenerateOptionInfo> GenerateOptionTable() {
  const GenerateOptions defaults;
  std::vector<GenerateOptionInfo> out;
  for (const Field& f : Fields()) out.push_back({f.key, f.get(defaults), f.meaning});
  return out;
}

void SetGenerateOption(GenerateOptions* options, const std::string& key, const std::string& value) {
  for (const Field& f : Fields()) {
    if (key != f.key) continue;
    if (!f.set(options, value)) {
      throw InputError("--set " + key + "=" + value + ": '" + value +
                       "' is not a valid value for " + key + " (default " +
                       f.get(GenerateOptions{}) + ")");
    }
    return;
  }
  std::string keys;
  for (const Field& f : Fields()) keys += (keys.empty() ? "" : ", ") + std::string(f.key);
  throw InputError("--set " + key + "=" + value + ": unknown key '" + key + "' (keys: " + keys +
                   ")");
}

}  // namespace salsa::sim::apartment
