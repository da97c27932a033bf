// The front-end cache's key (README "Front-end cache"): everything that
// determines a run's per-frame front-end output — the images (scene files,
// camera, the path the robot is driven along), what the detector and the
// stereo matcher make of them, and the exact laser scans (the laser's
// geometry) — and nothing else, so trials that differ only in noise seeds,
// `odometry.*`, `laser.range_noise_m`, `slam.*`, `grid.*` or the oracles share
// one entry.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "harness/scenario.h"

namespace salsa::harness {

struct FrontEndKey {
  std::string text;  // one "name=value" line per input, doubles to 17 digits
  std::string hash;  // ContentHash(text): the entry's folder name
};

// Throws std::runtime_error naming a scene file that cannot be read.
FrontEndKey FrontEndKeyFor(const Scenario& scenario);

// Why the cache cannot serve `scenario`, or nullopt. The faults that change
// the images (camera_dropout, frozen_frames, image_noise, image_blur,
// light_dim, object_moved) act on the rendered frames, which an entry does not
// hold: such a run computes its front end in full.
std::optional<std::string> FrontEndCacheUnsupported(const Scenario& scenario);

// The hash of a scene file and every file it references through a file="..."
// attribute (included scenes, textures, meshes), recursively, in order.
std::string SceneFilesHash(const std::filesystem::path& scene_xml);

}  // namespace salsa::harness
