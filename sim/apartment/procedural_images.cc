#include "sim/apartment/procedural_images.h"

#include <opencv2/imgproc.hpp>

#include <cstdint>

namespace salsa::sim::apartment {
namespace {

std::uint32_t Hash(int x, int y, std::uint32_t seed) {
  std::uint32_t h = seed * 0x9e3779b1u;
  h ^= static_cast<std::uint32_t>(x) * 0x27d4eb2du;
  h = (h ^ (h >> 15)) * 0x85ebca6bu;
  h ^= static_cast<std::uint32_t>(y) * 0x165667b1u;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  return h ^ (h >> 16);
}

// Integer value noise in [0, 255]: bilinear between lattice values every `cell` pixels.
int Noise(int x, int y, int cell, std::uint32_t seed) {
  const int xi = x / cell, yi = y / cell, fx = x % cell, fy = y % cell;
  auto v = [&](int a, int b) { return static_cast<int>(Hash(a, b, seed) & 255u); };
  const int top = v(xi, yi) * (cell - fx) + v(xi + 1, yi) * fx;
  const int bot = v(xi, yi + 1) * (cell - fx) + v(xi + 1, yi + 1) * fx;
  return (top * (cell - fy) + bot * fy) / (cell * cell);
}

cv::Vec3b Palette(int variant, int k) {
  static const cv::Vec3b colours[] = {{40, 40, 160}, {30, 120, 200}, {160, 90, 30},
                                      {60, 150, 60}, {140, 40, 120}, {200, 200, 60},
                                      {20, 20, 20},  {220, 220, 220}};
  return colours[(variant * 3 + k) % 8];
}

}  // namespace

const std::vector<std::string>& ProceduralFamilies() {
  static const std::vector<std::string> f = {"stripes_fine", "checker_fine", "dots_grid",
                                             "dark_noise",   "low_gradient", "sparse_text"};
  return f;
}

std::string ProceduralTags(const std::string& family) {
  if (family == "dark_noise") return "dark";
  if (family == "low_gradient" || family == "sparse_text") return "low_texture";
  return "repetitive";
}

cv::Mat3b DrawProcedural(const std::string& family, int variant, cv::Size size) {
  cv::Mat3b img(size, cv::Vec3b(230, 230, 230));
  const int w = size.width, h = size.height;
  const std::uint32_t seed = 0x5eed0000u + static_cast<std::uint32_t>(variant) * 7919u +
                             static_cast<std::uint32_t>(family.size()) * 104729u;
  const cv::Vec3b a = Palette(variant, 0), b = Palette(variant, 1);
  if (family == "stripes_fine") {
    const int period = 4 + 2 * (variant % 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        img(y, x) = ((x + (variant % 2 ? y : 0)) / (period / 2)) % 2 ? a : b;
  } else if (family == "checker_fine") {
    const int cell = 5 + 3 * (variant % 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        img(y, x) = ((x / cell) + (y / cell)) % 2 ? a : cv::Vec3b(245, 245, 240);
  } else if (family == "dots_grid") {
    img.setTo(cv::Vec3b(240, 238, 230));
    const int pitch = 10 + 4 * (variant % 3);
    for (int y = pitch / 2; y < h; y += pitch)
      for (int x = pitch / 2; x < w; x += pitch)
        cv::circle(img, {x, y}, pitch / 3, cv::Scalar(a[0], a[1], a[2]), cv::FILLED);
  } else if (family == "dark_noise") {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int n = Noise(x, y, 24 + 8 * variant, seed) / 10 + Noise(x, y, 6, seed + 1) / 24;
        img(y, x) = cv::Vec3b(static_cast<uchar>(8 + n), static_cast<uchar>(10 + n),
                              static_cast<uchar>(14 + n));
      }
    cv::putText(img, "NOCTURNE", {w / 8, h / 2}, cv::FONT_HERSHEY_SIMPLEX, w / 400.0,
                cv::Scalar(45, 45, 55), 2);
  } else if (family == "low_gradient") {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int t = (x * 256 / w + y * 256 / h) / 2;
        for (int c = 0; c < 3; ++c)
          img(y, x)[c] = static_cast<uchar>((a[c] * (256 - t) + 230 * t) / 256 / 2 + 100);
      }
    cv::circle(img, {w * 2 / 3, h / 3}, std::min(w, h) / 5,
               cv::Scalar(b[0] / 2 + 110, b[1] / 2 + 110, b[2] / 2 + 110), cv::FILLED, cv::LINE_AA);
  } else {  // sparse_text: a plain sheet with one line of small print
    img.setTo(cv::Vec3b(225 - 10 * (variant % 3), 228, 232));
    cv::putText(img, "minimal " + std::to_string(variant + 1), {w / 6, h * 3 / 4},
                cv::FONT_HERSHEY_PLAIN, w / 300.0, cv::Scalar(90, 90, 90), 1);
    cv::rectangle(img, {w / 6, h / 4}, {w / 6 + w / 10, h / 4 + w / 10},
                  cv::Scalar(b[0], b[1], b[2]), cv::FILLED);
  }
  return img;
}

cv::Mat3b DrawWallpaper(int variant, cv::Size size) {
  const cv::Vec3b ground = variant % 2 ? cv::Vec3b(200, 214, 226) : cv::Vec3b(170, 200, 190);
  cv::Mat3b img(size, ground);
  const cv::Scalar ink = variant % 2 ? cv::Scalar(120, 140, 170) : cv::Scalar(90, 130, 110);
  const int pitch = 32;
  for (int y = 0; y < size.height + pitch; y += pitch) {
    for (int x = ((y / pitch) % 2) * pitch / 2; x < size.width + pitch; x += pitch) {
      cv::ellipse(img, {x, y}, {7, 11}, 0, 0, 360, ink, 2, cv::LINE_AA);
      cv::circle(img, {x, y}, 2, ink, cv::FILLED);
    }
  }
  return img;
}

cv::Mat3b DrawTiles(int variant, cv::Size size) {
  const cv::Vec3b tile = variant % 2 ? cv::Vec3b(205, 205, 200) : cv::Vec3b(120, 150, 190);
  cv::Mat3b img(size, tile);
  const int pitch = size.width / 8;
  for (int k = 0; k <= 8; ++k) {
    cv::line(img, {k * pitch, 0}, {k * pitch, size.height}, cv::Scalar(90, 90, 90), 3);
    cv::line(img, {0, k * pitch}, {size.width, k * pitch}, cv::Scalar(90, 90, 90), 3);
  }
  return img;
}

}  // namespace salsa::sim::apartment
