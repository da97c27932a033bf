// A synthetic room-like frame for the saliency tests and benchmark: a flat,
// gently shaded wall, a floor strip, a textured poster (random coloured shapes and
// text) and a "camouflage" patch drawn only in two shades the wall itself has.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace salsa::saliency::testing {

struct SyntheticScene {
  cv::Mat bgr;                    // CV_8UC3
  std::vector<cv::Rect> posters;  // true visual features
  cv::Rect camouflage;            // textured, but only in wall colours
};

// Wall colour at a row: the base colour scaled from 0.86 (top) to 1.0 (wall bottom).
inline cv::Vec3b WallColour(int row, int wall_bottom) {
  const double k = 0.86 + 0.14 * row / std::max(1, wall_bottom - 1);
  return cv::Vec3b(static_cast<uchar>(150 * k), static_cast<uchar>(190 * k),
                   static_cast<uchar>(215 * k));
}

// Every draw is its own statement, in a fixed order: the order in which a
// call's arguments are evaluated is unspecified (gcc goes right to left, clang
// left to right), and `cv::Point(ux(rng), uy(rng))` drew another scene under
// clang. The order below is the one gcc used, so the scene the tests were
// written on is kept; SyntheticScene.IsTheSameImageOnEveryCompiler pins it.
inline void DrawPoster(cv::Mat& img, const cv::Rect& r, std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  img(r).setTo(cv::Scalar(245, 245, 245));
  cv::rectangle(img, r, cv::Scalar(30, 30, 30), 3);
  for (int k = 0; k < 14; ++k) {
    const int red = byte(rng), green = byte(rng), blue = byte(rng);
    const cv::Scalar colour(blue, green, red);
    // Ranges stay valid (lo <= hi) however small the poster is scaled.
    std::uniform_int_distribution<int> ux(r.x + 2, r.x + std::max(2, r.width - 20));
    std::uniform_int_distribution<int> uy(r.y + 2, r.y + std::max(2, r.height - 20));
    std::uniform_int_distribution<int> us(6, std::max(7, r.width / 5));
    const int y = uy(rng), x = ux(rng);
    const cv::Point p(x, y);
    const int s = us(rng);
    if (k % 2 == 0) {
      cv::circle(img, p, s / 2, colour, cv::FILLED);
    } else {
      cv::rectangle(img, cv::Rect(p, cv::Size(s, s * 2 / 3)) & r, colour, cv::FILLED);
    }
  }
  cv::putText(img, "SALSA 42", {r.x + 10, r.y + r.height - 12}, cv::FONT_HERSHEY_SIMPLEX,
              0.5 * r.width / 160.0, cv::Scalar(20, 20, 160), 2);
}

enum class Camouflage {
  kWallShades,  // blocks in exactly two shades the wall has (its top and bottom colours)
  kDarkerWall,  // the wall's colour at each row, blocks at 0.7 × it: hue and saturation of
                // the wall, a value the wall never has
};

inline void DrawCamouflage(cv::Mat& img, const cv::Rect& r, int wall_bottom, std::mt19937& rng,
                           Camouflage kind) {
  const cv::Vec3b dark = WallColour(0, wall_bottom),
                  light = WallColour(wall_bottom - 1, wall_bottom);
  if (kind == Camouflage::kWallShades) {
    img(r).setTo(cv::Scalar(light[0], light[1], light[2]));
  } else {
    for (int y = r.y; y < r.y + r.height; ++y) {
      const cv::Vec3b c = WallColour(y, wall_bottom);
      img(cv::Rect(r.x, y, r.width, 1)).setTo(cv::Scalar(c[0], c[1], c[2]));
    }
  }
  std::uniform_int_distribution<int> ux(r.x, r.x + std::max(0, r.width - 12));
  std::uniform_int_distribution<int> uy(r.y, r.y + std::max(0, r.height - 12));
  std::uniform_int_distribution<int> us(6, 22);
  for (int k = 0; k < 40; ++k) {
    const int h = us(rng), w = us(rng), y = uy(rng), x = ux(rng);
    const cv::Rect b = cv::Rect(x, y, w, h) & r;
    if (kind == Camouflage::kWallShades) {
      img(b).setTo(cv::Scalar(dark[0], dark[1], dark[2]));
    } else {
      for (int y = b.y; y < b.y + b.height; ++y) {
        const cv::Vec3b c = WallColour(y, wall_bottom);
        img(cv::Rect(b.x, y, b.width, 1)).setTo(cv::Scalar(0.7 * c[0], 0.7 * c[1], 0.7 * c[2]));
      }
    }
  }
}

inline SyntheticScene MakeSyntheticRoom(cv::Size size = {640, 480}, uint32_t seed = 7,
                                        Camouflage camouflage = Camouflage::kWallShades) {
  std::mt19937 rng(seed);
  SyntheticScene scene;
  scene.bgr.create(size, CV_8UC3);
  const int wall_bottom = size.height * 3 / 4;
  for (int r = 0; r < size.height; ++r) {
    const cv::Vec3b c = r < wall_bottom ? WallColour(r, wall_bottom) : cv::Vec3b(70, 85, 100);
    scene.bgr.row(r).setTo(cv::Scalar(c[0], c[1], c[2]));
  }
  const double sx = size.width / 640.0, sy = size.height / 480.0;
  auto scaled = [&](int x, int y, int w, int h) {
    return cv::Rect(int(x * sx), int(y * sy), std::max(1, int(w * sx)), std::max(1, int(h * sy)));
  };
  scene.posters = {scaled(70, 90, 170, 130), scaled(280, 60, 90, 120)};
  scene.camouflage = scaled(430, 110, 150, 120);
  for (const auto& p : scene.posters) DrawPoster(scene.bgr, p, rng);
  DrawCamouflage(scene.bgr, scene.camouflage, wall_bottom, rng, camouflage);
  return scene;
}

}  // namespace salsa::saliency::testing
