// The poster images a generated apartment draws from: the recipe's ten poster
// designs, procedural families (dark, low-texture, finely repetitive), and
// photographs and artworks from Debian's wallpaper packages, read and resized
// at generation time (nothing is copied into the repository).
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace salsa::sim::apartment {

struct PoolImage {
  std::string id;  // "recipe/travel", "procedural/stripes_fine_1", "mate-backgrounds/nature/Storm"
  std::string kind;  // "recipe", "procedural", "photograph" or "artwork"
  std::string
      tags;  // what makes it hard: "dark", "low_texture", "repetitive", "busy" (space separated)
  std::string package;    // the Debian package ("" for recipe and procedural images)
  std::string file;       // the source file, relative to the image root ("" when drawn in code)
  std::string licence;    // "GPL-2+", "CC-BY-SA-4.0", "project" (drawn by salsa's own code)
  std::string copyright;  // the holder, as the package's copyright file says
  bool Real() const { return !package.empty(); }
};

// Every image, in a fixed order: real images first, then drawn ones.
const std::vector<PoolImage>& ImagePool();

// The Debian packages the real images come from.
std::vector<std::string> ImagePackages();

// Throws EnvironmentError naming the first missing package and its install
// command when a real image's file is missing under `image_root`.
void CheckImagePackages(const std::filesystem::path& image_root);

// The image at `size` (BGR), cropped to the size's aspect around the centre and
// resized by area resampling in plain double arithmetic (the same pixels on every
// machine); drawn images are drawn at that size. Throws
// EnvironmentError when a real file cannot be read.
cv::Mat3b LoadPoolImage(const PoolImage& image, const std::filesystem::path& image_root,
                        cv::Size size);

}  // namespace salsa::sim::apartment
