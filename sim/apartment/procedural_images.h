// Images drawn in code for the generator: poster families that are hard for a
// salient-feature detector (dark, low-texture, finely repetitive) and the
// distractor textures (patterned wallpaper, floor tiles). Deterministic: the
// same family, variant and size give the same pixels on every machine (integer
// hash noise and OpenCV's integer rasteriser only).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace salsa::sim::apartment {

// "stripes_fine", "checker_fine", "dots_grid", "dark_noise", "low_gradient", "sparse_text".
const std::vector<std::string>& ProceduralFamilies();
// The tags of a family ("repetitive", "dark", "low_texture").
std::string ProceduralTags(const std::string& family);
// A poster of `family` (variant 0, 1, 2, ... changes colours and scale).
cv::Mat3b DrawProcedural(const std::string& family, int variant, cv::Size size);

// A damask-like repeated motif for a wallpaper panel (not a feature).
cv::Mat3b DrawWallpaper(int variant, cv::Size size);
// Square floor tiles with grout lines.
cv::Mat3b DrawTiles(int variant, cv::Size size);

}  // namespace salsa::sim::apartment
