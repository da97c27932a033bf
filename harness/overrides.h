// `--set key=value` overrides: a dotted path into the scenario's YAML tree and a
// YAML value, applied before validation so an override is checked exactly like
// the file (unknown keys, types, ranges).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace salsa::harness {

struct Override {
  std::string dotted_key;  // e.g. "camera.width_px" or "robot.start.x_m"
  std::string value;       // YAML text: "320", "true", "[[1, 2], [3, 4]]"
};

// Parses "key=value"; throws InputError naming the argument when malformed.
Override ParseOverride(const std::string& argument);

// Applies overrides in order to `root` (a mapping), creating missing mappings on
// the way. Throws InputError when a path runs through a non-mapping value.
void ApplyOverrides(YAML::Node& root, const std::vector<Override>& overrides);

}  // namespace salsa::harness
