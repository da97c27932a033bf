// The deterministic recipe for every texture of the three-room scene, as a
// library: salsa_make_textures (make_textures.cc) writes them under assets/,
// and `salsa generate` draws its procedural posters from the same recipe at
// the size of each poster.
//
// Randomness comes from std::mt19937_64 through our own integer maths (no
// std:: distributions), noise from an integer hash, drawing from OpenCV's
// integer rasteriser and Hershey fonts, and no transcendental functions of the
// C library, so the pixels are the same with every toolchain.
#include "assets/recipe/textures.h"

#include <map>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

// ---------------------------------------------------------------- randomness
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform integer in [lo, hi] (modulo bias is irrelevant here, and portable).
  int Int(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  // Uniform in [0, 1) from the top 53 bits.
  double Unit() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double Range(double a, double b) { return a + (b - a) * Unit(); }
  bool Chance(int percent) { return Int(0, 99) < percent; }

 private:
  std::mt19937_64 engine_;
};

std::uint32_t Hash(int x, int y, std::uint32_t seed) {
  std::uint32_t h = seed * 0x9e3779b9u;
  h ^= static_cast<std::uint32_t>(x) * 0x27d4eb2du;
  h = (h ^ (h >> 15)) * 0x85ebca6bu;
  h ^= static_cast<std::uint32_t>(y) * 0x165667b1u;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  return h ^ (h >> 16);
}

double Lattice(int x, int y, std::uint32_t seed) {
  return static_cast<double>(Hash(x, y, seed) & 0xffffffu) / 16777216.0;
}

// Smooth value noise in [0, 1).
double ValueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int xi = static_cast<int>(fx), yi = static_cast<int>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0 - 2.0 * tx);
  ty = ty * ty * (3.0 - 2.0 * ty);
  const double a = Lattice(xi, yi, seed), b = Lattice(xi + 1, yi, seed);
  const double c = Lattice(xi, yi + 1, seed), d = Lattice(xi + 1, yi + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

// Fractal sum of value noise, normalised to [0, 1).
double Fbm(double x, double y, std::uint32_t seed, int octaves) {
  double sum = 0.0, amp = 1.0, norm = 0.0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * ValueNoise(x, y, seed + 101u * static_cast<std::uint32_t>(i));
    norm += amp;
    amp *= 0.5;
    x *= 2.0;
    y *= 2.0;
  }
  return sum / norm;
}

// ---------------------------------------------------------------- drawing
using Bgr = cv::Vec3b;

cv::Scalar Rgb(int r, int g, int b) {
  return cv::Scalar(b, g, r);
}
Bgr RgbV(int r, int g, int b) {
  return Bgr(static_cast<uchar>(b), static_cast<uchar>(g), static_cast<uchar>(r));
}

Bgr Mix(Bgr a, Bgr b, double t) {
  Bgr out;
  for (int k = 0; k < 3; ++k) {
    const double v = a[k] + (b[k] - a[k]) * t;
    out[k] = cv::saturate_cast<uchar>(v);
  }
  return out;
}

void VerticalGradient(cv::Mat3b& img, cv::Rect r, Bgr top, Bgr bottom) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  for (int y = r.y; y < r.y + r.height; ++y) {
    const Bgr c = Mix(top, bottom, r.height > 1 ? double(y - r.y) / (r.height - 1) : 0.0);
    for (int x = r.x; x < r.x + r.width; ++x) img(y, x) = c;
  }
}

cv::Size TextSize(const std::string& s, int font, double scale, int thick) {
  int base = 0;
  return cv::getTextSize(s, font, scale, thick, &base);
}

// Text centred on cx with its baseline at y.
void CentredText(cv::Mat3b& img, const std::string& s, int cx, int y, int font, double scale,
                 cv::Scalar colour, int thick) {
  const cv::Size sz = TextSize(s, font, scale, thick);
  cv::putText(img, s, cv::Point(cx - sz.width / 2, y), font, scale, colour, thick, cv::LINE_AA);
}

// The largest scale (<= max_scale) at which s fits into width pixels.
double FitScale(const std::string& s, int font, int thick, int width, double max_scale) {
  const cv::Size unit = TextSize(s, font, 1.0, thick);
  const double fit = static_cast<double>(width) / std::max(1, unit.width);
  return std::min(fit, max_scale);
}

// Text centred on cx, scaled to fit width, baseline at y.
void FittedText(cv::Mat3b& img, const std::string& s, int cx, int y, int width, int font,
                double max_scale, cv::Scalar colour, int thick) {
  CentredText(img, s, cx, y, font, FitScale(s, font, thick, width, max_scale), colour, thick);
}

cv::Scalar RandomColour(Rng& rng, int lo = 20, int hi = 235) {
  return cv::Scalar(rng.Int(lo, hi), rng.Int(lo, hi), rng.Int(lo, hi));
}

// A line of random "words" (lorem-like), for small print.
std::string Words(Rng& rng, int n_words) {
  static const char* kSyl[] = {"ka", "lo",  "mi",  "ra",  "te", "su", "van", "dor", "el", "qui",
                               "no", "bis", "tor", "ame", "sa", "pe", "lux", "vi",  "or", "ne"};
  std::string out;
  for (int w = 0; w < n_words; ++w) {
    if (w) out += ' ';
    const int syl = rng.Int(1, 3);
    for (int s = 0; s < syl; ++s) out += kSyl[rng.Int(0, 19)];
  }
  return out;
}

void SmallPrint(cv::Mat3b& img, Rng& rng, cv::Rect box, int lines, cv::Scalar colour,
                double scale = 0.32) {
  const int step = box.height / std::max(1, lines);
  for (int i = 0; i < lines; ++i) {
    std::string s = Words(rng, 8);
    while (TextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1).width > box.width && s.size() > 4)
      s.pop_back();
    cv::putText(img, s, cv::Point(box.x, box.y + step * (i + 1) - 2), cv::FONT_HERSHEY_SIMPLEX,
                scale, colour, 1, cv::LINE_AA);
  }
}

void Border(cv::Mat3b& img, int px, cv::Scalar colour) {
  cv::rectangle(img, cv::Rect(0, 0, img.cols, img.rows), colour, 2 * px);
}

// Poster image size: the long side has 512 pixels, the short side follows
// the physical aspect ratio.
cv::Size PosterSize(double w_m, double h_m) {
  if (w_m >= h_m) return {512, static_cast<int>(512.0 * h_m / w_m + 0.5)};
  return {static_cast<int>(512.0 * w_m / h_m + 0.5), 512};
}

// ---------------------------------------------------------------- posters
// 1. Travel poster: sunset, layered mountains, sea, big lettering.
cv::Mat3b Travel(cv::Size size) {
  Rng rng(0x7261766c01ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  VerticalGradient(img, {0, 0, w, h * 3 / 5}, RgbV(255, 140, 60), RgbV(120, 40, 120));
  // Sun with horizontal stripes cut out.
  const cv::Point sun(w * 2 / 3, h * 2 / 5);
  cv::circle(img, sun, w / 5, Rgb(255, 225, 90), cv::FILLED, cv::LINE_AA);
  for (int i = 0; i < 5; ++i) {
    const int y = sun.y + 4 + i * 11;
    VerticalGradient(img, {0, y, w, 3 + i}, RgbV(205, 90, 90), RgbV(205, 90, 90));
  }
  // Mountain ranges from far (light) to near (dark).
  const Bgr far_c = RgbV(150, 70, 130), near_c = RgbV(40, 20, 60);
  for (int layer = 0; layer < 4; ++layer) {
    const double t = layer / 3.0;
    const Bgr c = Mix(far_c, near_c, t);
    const int base = h * (45 + layer * 5) / 100;
    for (int x = 0; x < w; ++x) {
      const double n = Fbm(x / 60.0, layer * 7.3, 11u + layer, 4);
      const int top = base - static_cast<int>((n - 0.3) * h * (0.25 - 0.04 * layer));
      for (int y = std::max(0, top); y < h * 3 / 5; ++y) img(y, x) = c;
    }
  }
  // Sea with wave strokes.
  VerticalGradient(img, {0, h * 3 / 5, w, h - h * 3 / 5}, RgbV(30, 90, 150), RgbV(10, 30, 70));
  for (int i = 0; i < 60; ++i) {
    const int y = rng.Int(h * 3 / 5 + 3, h - 80);
    const int x = rng.Int(0, w - 40);
    cv::line(img, {x, y}, {x + rng.Int(10, 40), y}, Rgb(230, 170, 120), 1, cv::LINE_AA);
  }
  // A sailing boat.
  const int bx = w / 4, by = h * 3 / 5 + 30;
  std::vector<cv::Point> hull = {
      {bx - 30, by}, {bx + 30, by}, {bx + 20, by + 10}, {bx - 20, by + 10}};
  cv::fillConvexPoly(img, hull, Rgb(30, 20, 20), cv::LINE_AA);
  std::vector<cv::Point> sail = {{bx, by - 2}, {bx, by - 55}, {bx + 25, by - 2}};
  cv::fillConvexPoly(img, sail, Rgb(250, 245, 230), cv::LINE_AA);
  std::vector<cv::Point> jib = {{bx - 3, by - 2}, {bx - 3, by - 45}, {bx - 22, by - 2}};
  cv::fillConvexPoly(img, jib, Rgb(220, 60, 50), cv::LINE_AA);
  // Lettering.
  cv::rectangle(img, cv::Rect(0, 0, w, 70), Rgb(250, 240, 215), cv::FILLED);
  FittedText(img, "VISIT", w / 2, 32, w - 120, cv::FONT_HERSHEY_TRIPLEX, 0.8, Rgb(120, 30, 60), 2);
  FittedText(img, "PORTO AZUL", w / 2, 62, w - 30, cv::FONT_HERSHEY_TRIPLEX, 1.3, Rgb(200, 60, 40),
             2);
  cv::rectangle(img, cv::Rect(0, h - 70, w, 70), Rgb(250, 240, 215), cv::FILLED);
  FittedText(img, "BY NIGHT TRAIN", w / 2, h - 42, w - 60, cv::FONT_HERSHEY_DUPLEX, 0.9,
             Rgb(20, 60, 110), 2);
  FittedText(img, "SUD-EXPRESS  *  1936  *  3 DAYS", w / 2, h - 16, w - 40,
             cv::FONT_HERSHEY_SIMPLEX, 0.6, Rgb(60, 60, 60), 1);
  Border(img, 6, Rgb(60, 30, 40));
  return img;
}

// 2. Abstract art print in the manner of a 1920s constructivist canvas.
cv::Mat3b Abstract(cv::Size size) {
  Rng rng(0x61627374ULL);
  cv::Mat3b img(size, RgbV(240, 230, 205));
  const int w = size.width, h = size.height;
  const cv::Scalar palette[] = {Rgb(210, 40, 40),  Rgb(30, 60, 160),  Rgb(240, 190, 20),
                                Rgb(20, 20, 20),   Rgb(40, 140, 80),  Rgb(230, 110, 30),
                                Rgb(120, 50, 150), Rgb(90, 180, 210), Rgb(180, 30, 100)};
  auto pick = [&]() { return palette[rng.Int(0, 8)]; };
  // Big background planes.
  for (int i = 0; i < 5; ++i) {
    std::vector<cv::Point> quad;
    const int cx = rng.Int(0, w), cy = rng.Int(0, h);
    for (int k = 0; k < 4; ++k) quad.push_back({cx + rng.Int(-150, 150), cy + rng.Int(-150, 150)});
    cv::Mat3b layer = img.clone();
    cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{quad}, pick(), cv::LINE_AA);
    cv::addWeighted(img, 0.55, layer, 0.45, 0.0, img);
  }
  // Concentric circles.
  for (int i = 0; i < 6; ++i) {
    const cv::Point c(rng.Int(40, w - 40), rng.Int(40, h - 40));
    int r = rng.Int(25, 80);
    while (r > 4) {
      cv::circle(img, c, r, pick(), cv::FILLED, cv::LINE_AA);
      r -= rng.Int(5, 18);
    }
  }
  // Triangles and bars.
  for (int i = 0; i < 14; ++i) {
    std::vector<cv::Point> tri;
    const int cx = rng.Int(0, w), cy = rng.Int(0, h);
    for (int k = 0; k < 3; ++k) tri.push_back({cx + rng.Int(-60, 60), cy + rng.Int(-60, 60)});
    cv::fillConvexPoly(img, tri, pick(), cv::LINE_AA);
  }
  for (int i = 0; i < 18; ++i) {
    const cv::Point a(rng.Int(0, w), rng.Int(0, h)), b(rng.Int(0, w), rng.Int(0, h));
    cv::line(img, a, b, pick(), rng.Int(1, 7), cv::LINE_AA);
  }
  // Checker strip and a grid of small squares.
  const int gx = rng.Int(20, w - 140), gy = rng.Int(20, h - 80);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 8; ++c)
      if ((r + c) % 2 == 0)
        cv::rectangle(img, cv::Rect(gx + c * 15, gy + r * 15, 15, 15), pick(), cv::FILLED);
  // Arcs.
  for (int i = 0; i < 8; ++i) {
    cv::ellipse(img, cv::Point(rng.Int(0, w), rng.Int(0, h)),
                cv::Size(rng.Int(30, 120), rng.Int(30, 120)), rng.Int(0, 359), 0, rng.Int(60, 240),
                pick(), rng.Int(2, 5), cv::LINE_AA);
  }
  cv::putText(img, "W.K. 1923", cv::Point(w - 150, h - 22), cv::FONT_HERSHEY_SCRIPT_SIMPLEX, 0.8,
              Rgb(30, 30, 30), 1, cv::LINE_AA);
  Border(img, 14, Rgb(250, 250, 245));
  Border(img, 4, Rgb(40, 30, 25));
  return img;
}

// 3. A business chart: bars, a line series, gridlines, labels, legend.
cv::Mat3b Chart(cv::Size size) {
  Rng rng(0x6368617274ULL);
  cv::Mat3b img(size, RgbV(252, 252, 248));
  const int w = size.width, h = size.height;
  cv::rectangle(img, cv::Rect(0, 0, w, 44), Rgb(20, 50, 100), cv::FILLED);
  FittedText(img, "QUARTERLY RESULTS 2007", w / 2, 31, w - 60, cv::FONT_HERSHEY_DUPLEX, 1.0,
             Rgb(255, 255, 255), 2);
  const cv::Rect plot(56, 64, w - 76, h - 120);
  for (int i = 0; i <= 5; ++i) {
    const int y = plot.y + plot.height - i * plot.height / 5;
    cv::line(img, {plot.x, y}, {plot.x + plot.width, y}, Rgb(200, 200, 200), 1);
    cv::putText(img, std::to_string(i * 20), {plot.x - 34, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                Rgb(40, 40, 40), 1, cv::LINE_AA);
  }
  cv::line(img, {plot.x, plot.y}, {plot.x, plot.y + plot.height}, Rgb(20, 20, 20), 2);
  cv::line(img, {plot.x, plot.y + plot.height}, {plot.x + plot.width, plot.y + plot.height},
           Rgb(20, 20, 20), 2);
  static const char* kMonths[] = {"JAN", "FEB", "MAR", "APR", "MAY", "JUN",
                                  "JUL", "AUG", "SEP", "OCT", "NOV", "DEC"};
  const cv::Scalar bar_colours[] = {Rgb(230, 90, 40), Rgb(60, 150, 200), Rgb(120, 180, 60)};
  const int slot = plot.width / 12;
  std::vector<cv::Point> line_pts;
  for (int m = 0; m < 12; ++m) {
    const int x0 = plot.x + m * slot + 4;
    for (int s = 0; s < 3; ++s) {
      const int v = rng.Int(15, 95);
      const int bh = v * plot.height / 100;
      cv::rectangle(
          img, cv::Rect(x0 + s * (slot - 8) / 3, plot.y + plot.height - bh, (slot - 8) / 3, bh),
          bar_colours[s], cv::FILLED);
    }
    line_pts.push_back(
        {x0 + slot / 2 - 4, plot.y + plot.height - rng.Int(30, 90) * plot.height / 100});
    cv::putText(img, kMonths[m], {x0 - 2, plot.y + plot.height + 16}, cv::FONT_HERSHEY_SIMPLEX,
                0.36, Rgb(30, 30, 30), 1, cv::LINE_AA);
  }
  cv::polylines(img, line_pts, false, Rgb(180, 20, 60), 2, cv::LINE_AA);
  for (const auto& p : line_pts) {
    cv::circle(img, p, 5, Rgb(255, 255, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(img, p, 5, Rgb(180, 20, 60), 2, cv::LINE_AA);
  }
  // Legend.
  const cv::Rect legend(w - 170, 70, 150, 70);
  cv::rectangle(img, legend, Rgb(255, 255, 255), cv::FILLED);
  cv::rectangle(img, legend, Rgb(80, 80, 80), 1);
  static const char* kSeries[] = {"NORTH", "SOUTH", "EXPORT"};
  for (int s = 0; s < 3; ++s) {
    cv::rectangle(img, cv::Rect(legend.x + 8, legend.y + 8 + s * 20, 14, 12), bar_colours[s],
                  cv::FILLED);
    cv::putText(img, kSeries[s], {legend.x + 30, legend.y + 19 + s * 20}, cv::FONT_HERSHEY_SIMPLEX,
                0.42, Rgb(20, 20, 20), 1, cv::LINE_AA);
  }
  cv::putText(img, "units: k EUR   source: internal ledger", {plot.x, h - 14},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, Rgb(90, 90, 90), 1, cv::LINE_AA);
  Border(img, 3, Rgb(20, 50, 100));
  return img;
}

// 4. Movie-style poster: star field, ringed planet, silhouette, credits.
cv::Mat3b Movie(cv::Size size) {
  Rng rng(0x6d6f766965ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  VerticalGradient(img, {0, 0, w, h}, RgbV(5, 5, 25), RgbV(60, 15, 50));
  for (int i = 0; i < 260; ++i) {
    const int v = rng.Int(120, 255);
    cv::circle(img, {rng.Int(0, w - 1), rng.Int(0, h * 2 / 3)}, rng.Chance(90) ? 0 : 1,
               cv::Scalar(v, v, std::min(255, v + 20)), cv::FILLED);
  }
  // Planet with bands and a ring.
  const cv::Point pc(w / 2 + 20, h / 3);
  const int pr = w / 4;
  for (int y = -pr; y <= pr; ++y)
    for (int x = -pr; x <= pr; ++x) {
      if (x * x + y * y > pr * pr) continue;
      const double band = Fbm((y + pr) / 9.0, x / 80.0, 5u, 3);
      const double shade = 0.45 + 0.55 * double(pr - x) / (2 * pr);
      const Bgr c = Mix(RgbV(210, 120, 60), RgbV(250, 220, 160), band);
      img(pc.y + y, pc.x + x) = Mix(RgbV(0, 0, 0), c, shade);
    }
  cv::ellipse(img, pc, cv::Size(pr * 17 / 10, pr / 4), -12, 190, 350, Rgb(230, 200, 150), 4,
              cv::LINE_AA);
  cv::ellipse(img, pc, cv::Size(pr * 15 / 10, pr / 5), -12, 190, 350, Rgb(160, 130, 100), 2,
              cv::LINE_AA);
  // Ground and a figure in a space suit.
  std::vector<cv::Point> ground;
  for (int x = 0; x <= w; x += 8)
    ground.push_back({x, h * 66 / 100 - int(Fbm(x / 40.0, 1.0, 9u, 3) * 40)});
  ground.push_back({w, h});
  ground.push_back({0, h});
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{ground}, Rgb(20, 10, 25), cv::LINE_AA);
  const int fx = w / 3, fy = h * 62 / 100;
  cv::circle(img, {fx, fy - 70}, 14, Rgb(200, 210, 230), cv::FILLED, cv::LINE_AA);
  cv::circle(img, {fx + 3, fy - 71}, 8, Rgb(40, 80, 160), cv::FILLED, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(fx - 14, fy - 56, 28, 36), Rgb(200, 210, 230), cv::FILLED);
  cv::rectangle(img, cv::Rect(fx - 24, fy - 54, 10, 22), Rgb(150, 150, 170), cv::FILLED);
  cv::line(img, {fx - 9, fy - 20}, {fx - 14, fy + 8}, Rgb(200, 210, 230), 9, cv::LINE_AA);
  cv::line(img, {fx + 9, fy - 20}, {fx + 16, fy + 8}, Rgb(200, 210, 230), 9, cv::LINE_AA);
  cv::line(img, {fx + 14, fy - 50}, {fx + 34, fy - 70}, Rgb(200, 210, 230), 7, cv::LINE_AA);
  // Title, tagline, credits.
  FittedText(img, "NEBULA", w / 2, h * 76 / 100, w - 40, cv::FONT_HERSHEY_TRIPLEX, 2.0,
             Rgb(255, 200, 40), 3);
  FittedText(img, "D R I F T", w / 2, h * 83 / 100, w - 110, cv::FONT_HERSHEY_DUPLEX, 1.2,
             Rgb(255, 120, 40), 2);
  FittedText(img, "NO SIGNAL. NO WAY HOME.", w / 2, h * 87 / 100, w - 80, cv::FONT_HERSHEY_SIMPLEX,
             0.6, Rgb(200, 200, 220), 1);
  SmallPrint(img, rng, cv::Rect(20, h * 88 / 100, w - 40, 40), 3, Rgb(160, 160, 180), 0.3);
  cv::rectangle(img, cv::Rect(w - 70, h - 30, 54, 20), Rgb(220, 220, 220), 1);
  cv::putText(img, "PG-13", {w - 64, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45, Rgb(220, 220, 220), 1,
              cv::LINE_AA);
  cv::putText(img, "IN CINEMAS MAY 9", {16, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              Rgb(255, 200, 40), 1, cv::LINE_AA);
  return img;
}

// 5. An old sea chart: fractal coastlines, graticule, towns, compass rose.
cv::Mat3b Map(cv::Size size) {
  Rng rng(0x6d6170ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double n = Fbm(x / 110.0, y / 110.0, 77u, 5);
      const double land = n + 0.18 * double(x) / w - 0.05;
      if (land < 0.52) {
        const double d = std::min(1.0, (0.52 - land) * 5.0);
        img(y, x) = Mix(RgbV(150, 200, 215), RgbV(70, 120, 170), d);
      } else {
        const double e = std::min(1.0, (land - 0.52) * 4.0);
        Bgr c = e < 0.4 ? Mix(RgbV(200, 210, 140), RgbV(140, 170, 90), e / 0.4)
                        : Mix(RgbV(140, 170, 90), RgbV(150, 110, 70), (e - 0.4) / 0.6);
        img(y, x) = c;
      }
    }
  // Coastline contour.
  cv::Mat1b mask(size);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask(y, x) =
          (Fbm(x / 110.0, y / 110.0, 77u, 5) + 0.18 * double(x) / w - 0.05) >= 0.52 ? 255 : 0;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  cv::drawContours(img, contours, -1, Rgb(60, 50, 40), 1, cv::LINE_AA);
  // Graticule.
  for (int x = 0; x < w; x += 64) cv::line(img, {x, 0}, {x, h}, Rgb(90, 80, 70), 1);
  for (int y = 0; y < h; y += 64) cv::line(img, {0, y}, {w, y}, Rgb(90, 80, 70), 1);
  // Towns and roads on land.
  static const char* kTowns[] = {"Aldmere", "Brisk", "Covehold", "Dunmarch", "Eastly",
                                 "Farrow",  "Galen", "Hythe",    "Ilsey",    "Jorvik"};
  std::vector<cv::Point> towns;
  for (int tries = 0; tries < 400 && towns.size() < 10; ++tries) {
    const cv::Point p(rng.Int(30, w - 90), rng.Int(40, h - 30));
    if (!mask(p.y, p.x)) continue;
    bool near = false;
    for (const auto& q : towns) near |= std::abs(q.x - p.x) + std::abs(q.y - p.y) < 70;
    if (!near) towns.push_back(p);
  }
  for (std::size_t i = 1; i < towns.size(); ++i)
    cv::line(img, towns[i - 1], towns[i], Rgb(170, 40, 30), 2, cv::LINE_AA);
  for (std::size_t i = 0; i < towns.size(); ++i) {
    cv::circle(img, towns[i], 4, Rgb(20, 20, 20), cv::FILLED, cv::LINE_AA);
    cv::putText(img, kTowns[i], towns[i] + cv::Point(6, -4), cv::FONT_HERSHEY_COMPLEX_SMALL, 0.7,
                Rgb(20, 20, 20), 1, cv::LINE_AA);
  }
  // Compass rose.
  const cv::Point cr(60, h - 60);
  cv::circle(img, cr, 34, Rgb(250, 240, 220), cv::FILLED, cv::LINE_AA);
  cv::circle(img, cr, 34, Rgb(60, 40, 30), 1, cv::LINE_AA);
  std::vector<cv::Point> n_arrow = {{cr.x, cr.y - 32}, {cr.x + 7, cr.y}, {cr.x - 7, cr.y}};
  std::vector<cv::Point> s_arrow = {{cr.x, cr.y + 32}, {cr.x + 7, cr.y}, {cr.x - 7, cr.y}};
  std::vector<cv::Point> e_arrow = {{cr.x + 32, cr.y}, {cr.x, cr.y + 6}, {cr.x, cr.y - 6}};
  std::vector<cv::Point> w_arrow = {{cr.x - 32, cr.y}, {cr.x, cr.y + 6}, {cr.x, cr.y - 6}};
  cv::fillConvexPoly(img, n_arrow, Rgb(170, 30, 30), cv::LINE_AA);
  cv::fillConvexPoly(img, s_arrow, Rgb(40, 40, 40), cv::LINE_AA);
  cv::fillConvexPoly(img, e_arrow, Rgb(90, 90, 90), cv::LINE_AA);
  cv::fillConvexPoly(img, w_arrow, Rgb(90, 90, 90), cv::LINE_AA);
  cv::putText(img, "N", {cr.x - 6, cr.y - 38}, cv::FONT_HERSHEY_TRIPLEX, 0.6, Rgb(20, 20, 20), 1,
              cv::LINE_AA);
  // Cartouche.
  const cv::Rect cart(w - 220, h - 66, 200, 50);
  cv::rectangle(img, cart, Rgb(245, 235, 210), cv::FILLED);
  cv::rectangle(img, cart, Rgb(60, 40, 30), 2);
  FittedText(img, "CARTA MARINA", cart.x + cart.width / 2, cart.y + 24, cart.width - 20,
             cv::FONT_HERSHEY_TRIPLEX, 0.8, Rgb(60, 30, 20), 1);
  FittedText(img, "of the Northern Isles  MDCCXII", cart.x + cart.width / 2, cart.y + 42,
             cart.width - 20, cv::FONT_HERSHEY_COMPLEX_SMALL, 0.6, Rgb(60, 30, 20), 1);
  Border(img, 8, Rgb(70, 45, 30));
  return img;
}

// 6. A wall calendar: a picture on top, the month grid below.
cv::Mat3b Calendar(cv::Size size) {
  Rng rng(0x63616cULL);
  cv::Mat3b img(size, RgbV(250, 250, 250));
  const int w = size.width, h = size.height;
  // Picture: a striped hot-air balloon over fields.
  const cv::Rect pic(16, 16, w - 32, h * 45 / 100);
  VerticalGradient(img, pic, RgbV(90, 160, 230), RgbV(200, 230, 250));
  for (int i = 0; i < 7; ++i) {
    const int y = pic.y + pic.height * 7 / 10 + i * (pic.height * 3 / 10) / 7;
    cv::rectangle(img, cv::Rect(pic.x, y, pic.width, pic.height * 3 / 10 / 7 + 1),
                  i % 2 ? Rgb(120, 170, 60) : Rgb(200, 180, 60), cv::FILLED);
  }
  const cv::Point bc(pic.x + pic.width / 2, pic.y + pic.height * 38 / 100);
  const int br = pic.height / 4;
  const cv::Scalar stripes[] = {Rgb(220, 40, 40),   Rgb(250, 200, 30), Rgb(40, 90, 200),
                                Rgb(250, 250, 250), Rgb(40, 160, 80),  Rgb(240, 120, 30)};
  for (int i = 0; i < 6; ++i) {
    const int a = -90 + i * 30;
    cv::ellipse(img, bc, cv::Size(br, br), 0, a - 90, a - 60, stripes[i], cv::FILLED, cv::LINE_AA);
    cv::ellipse(img, bc, cv::Size(br, br), 0, -a - 120 + 180, -a - 90 + 180, stripes[5 - i],
                cv::FILLED, cv::LINE_AA);
  }
  cv::circle(img, bc, br, Rgb(60, 30, 30), 1, cv::LINE_AA);
  cv::line(img, {bc.x - br / 2, bc.y + br * 9 / 10}, {bc.x - 8, bc.y + br + 22}, Rgb(60, 40, 30), 1,
           cv::LINE_AA);
  cv::line(img, {bc.x + br / 2, bc.y + br * 9 / 10}, {bc.x + 8, bc.y + br + 22}, Rgb(60, 40, 30), 1,
           cv::LINE_AA);
  cv::rectangle(img, cv::Rect(bc.x - 9, bc.y + br + 22, 18, 14), Rgb(140, 90, 40), cv::FILLED);
  for (int i = 0; i < 4; ++i) {
    const cv::Point c(pic.x + rng.Int(20, pic.width - 20), pic.y + rng.Int(15, pic.height / 2));
    for (int k = 0; k < 4; ++k)
      cv::circle(img, c + cv::Point(k * 9 - 13, (k % 2) * -5), 9, Rgb(255, 255, 255), cv::FILLED,
                 cv::LINE_AA);
  }
  cv::rectangle(img, pic, Rgb(40, 40, 40), 1);
  // Month heading and grid.
  const int top = pic.y + pic.height + 10;
  FittedText(img, "OCTOBER 2008", w / 2, top + 30, w - 80, cv::FONT_HERSHEY_DUPLEX, 1.1,
             Rgb(180, 30, 30), 2);
  static const char* kDays[] = {"MO", "TU", "WE", "TH", "FR", "SA", "SU"};
  const int gx = 18, gy = top + 46, cw = (w - 36) / 7, ch = (h - gy - 16) / 6;
  for (int d = 0; d < 7; ++d)
    CentredText(img, kDays[d], gx + d * cw + cw / 2, gy + 14, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                d == 6 ? Rgb(200, 30, 30) : Rgb(40, 40, 40), 1);
  const int first = 2;  // 1 October 2008 was a Wednesday.
  for (int day = 1; day <= 31; ++day) {
    const int cell = first + day - 1, col = cell % 7, row = cell / 7;
    const cv::Rect r(gx + col * cw, gy + 20 + row * ch, cw, ch);
    cv::rectangle(img, r, Rgb(180, 180, 180), 1);
    const cv::Scalar c = col == 6 ? Rgb(200, 30, 30) : Rgb(30, 30, 30);
    cv::putText(img, std::to_string(day), {r.x + 4, r.y + 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, c, 1,
                cv::LINE_AA);
    if (day == 14 || day == 27)
      cv::circle(img, {r.x + cw / 2, r.y + ch / 2}, ch / 2 - 2, Rgb(30, 90, 220), 2, cv::LINE_AA);
    if (day == 9)
      cv::putText(img, "dentist", {r.x + 3, r.y + ch - 5}, cv::FONT_HERSHEY_PLAIN, 0.7,
                  Rgb(30, 90, 220), 1, cv::LINE_AA);
    if (day == 21)
      cv::putText(img, "Ana b-day", {r.x + 2, r.y + ch - 5}, cv::FONT_HERSHEY_PLAIN, 0.6,
                  Rgb(30, 90, 220), 1, cv::LINE_AA);
  }
  cv::circle(img, {w / 2, 8}, 4, Rgb(90, 90, 90), cv::FILLED, cv::LINE_AA);
  Border(img, 2, Rgb(120, 120, 120));
  return img;
}

// 7. A procedural landscape "photograph" in a frame: clouds, mountains, lake, trees, a house.
cv::Mat3b Landscape(cv::Size size) {
  Rng rng(0x6c616e64ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  const int horizon = h * 58 / 100;
  for (int y = 0; y < horizon; ++y)
    for (int x = 0; x < w; ++x) {
      const Bgr sky = Mix(RgbV(70, 130, 210), RgbV(190, 215, 240), double(y) / horizon);
      const double cloud = Fbm(x / 90.0, y / 35.0, 3u, 5);
      img(y, x) = Mix(sky, RgbV(250, 250, 252), std::max(0.0, (cloud - 0.5) * 2.6));
    }
  std::vector<int> far(w), near_hill(w);
  for (int x = 0; x < w; ++x) {
    far[x] = horizon - 20 - static_cast<int>(Fbm(x / 70.0, 0.5, 21u, 5) * h * 0.35);
    near_hill[x] = horizon + 6 - static_cast<int>(Fbm(x / 120.0, 4.5, 31u, 4) * h * 0.22);
  }
  for (int x = 0; x < w; ++x)
    for (int y = std::max(0, far[x]); y < horizon; ++y) {
      const double snow = (y - far[x]) < 10 && far[x] < horizon - 95 ? 1.0 : 0.0;
      const double t = Fbm(x / 12.0, y / 12.0, 41u, 3);
      img(y, x) = snow > 0 ? RgbV(235, 238, 245) : Mix(RgbV(95, 110, 140), RgbV(130, 140, 165), t);
    }
  // Lake on the right half below the horizon, meadow elsewhere.
  for (int y = horizon; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double lake_edge = w * 0.45 + (y - horizon) * 0.9;
      const double t = Fbm(x / 14.0, y / 6.0, 51u, 4);
      if (x > lake_edge && y < horizon + h * 0.22) {
        const int my = 2 * horizon - y;
        // Rows at or below the horizon are not drawn yet: the horizon row mirrors the one above it.
        const Bgr refl = my >= 0 && my < horizon ? img(my, x)
                         : my >= horizon         ? img(horizon - 1, x)
                                                 : RgbV(70, 110, 160);
        img(y, x) =
            Mix(Mix(refl, RgbV(40, 80, 120), 0.45), RgbV(220, 230, 240), t > 0.7 ? 0.3 : 0.0);
      } else {
        img(y, x) = Mix(RgbV(70, 120, 40), RgbV(150, 170, 60), t);
      }
    }
  for (int x = 0; x < w; ++x)
    for (int y = std::max(0, near_hill[x]); y < horizon + 6; ++y)
      if (x < w * 0.55)
        img(y, x) = Mix(RgbV(50, 95, 40), RgbV(90, 130, 50), Fbm(x / 9.0, y / 9.0, 61u, 3));
  // Trees.
  for (int i = 0; i < 26; ++i) {
    const int x = rng.Int(5, w * 45 / 100);
    const int base = rng.Int(horizon, h - 30);
    const int th = rng.Int(25, 60) * (base - horizon + 60) / 120;
    std::vector<cv::Point> tree = {{x, base - th}, {x + th / 3, base}, {x - th / 3, base}};
    cv::line(img, {x, base}, {x, base + th / 6}, Rgb(70, 45, 25), std::max(1, th / 12));
    cv::fillConvexPoly(img, tree, Rgb(rng.Int(20, 40), rng.Int(60, 90), rng.Int(25, 40)),
                       cv::LINE_AA);
  }
  // A red-roofed house.
  const int hx = w * 30 / 100, hy = horizon + 28;
  cv::rectangle(img, cv::Rect(hx, hy, 44, 26), Rgb(235, 225, 200), cv::FILLED);
  std::vector<cv::Point> roof = {{hx - 6, hy}, {hx + 22, hy - 20}, {hx + 50, hy}};
  cv::fillConvexPoly(img, roof, Rgb(170, 40, 30), cv::LINE_AA);
  cv::rectangle(img, cv::Rect(hx + 6, hy + 8, 8, 8), Rgb(60, 80, 110), cv::FILLED);
  cv::rectangle(img, cv::Rect(hx + 28, hy + 10, 9, 16), Rgb(90, 50, 30), cv::FILLED);
  // Frame: white mat and dark wood, a small brass label.
  Border(img, 16, Rgb(245, 242, 235));
  Border(img, 8, Rgb(60, 38, 22));
  cv::rectangle(img, cv::Rect(w / 2 - 50, h - 15, 100, 9), Rgb(190, 160, 80), cv::FILLED);
  return img;
}

// 8. Concert poster: concentric rings, diagonal stripes, bold type.
cv::Mat3b Concert(cv::Size size) {
  Rng rng(0x636f6e63ULL);
  cv::Mat3b img(size, RgbV(235, 30, 120));
  const int w = size.width, h = size.height;
  for (int i = -h; i < w + h; i += 28) {
    std::vector<cv::Point> band = {
        {i, h}, {i + 14, h}, {i + 14 + h / 2, h / 2}, {i + h / 2, h / 2}};
    cv::fillConvexPoly(img, band, Rgb(250, 90, 150), cv::LINE_AA);
  }
  const cv::Point c(w * 62 / 100, h * 33 / 100);
  const cv::Scalar ring[] = {Rgb(20, 20, 30), Rgb(255, 230, 0), Rgb(0, 200, 220),
                             Rgb(255, 255, 255)};
  for (int r = 150, k = 0; r > 6; r -= 14, ++k)
    cv::circle(img, c, r, ring[k % 4], cv::FILLED, cv::LINE_AA);
  // A guitar-ish silhouette: body ellipses and a neck.
  cv::ellipse(img, cv::Point(w / 4, h * 48 / 100), cv::Size(40, 34), 30, 0, 360, Rgb(20, 20, 30),
              cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, cv::Point(w / 4 + 30, h * 48 / 100 - 30), cv::Size(30, 26), 30, 0, 360,
              Rgb(20, 20, 30), cv::FILLED, cv::LINE_AA);
  cv::line(img, {w / 4 + 40, h * 48 / 100 - 44}, {w / 4 + 110, h * 48 / 100 - 150}, Rgb(20, 20, 30),
           9, cv::LINE_AA);
  cv::circle(img, {w / 4 + 12, h * 48 / 100 - 10}, 10, Rgb(255, 230, 0), cv::FILLED, cv::LINE_AA);
  const int ty = h * 66 / 100;
  cv::rectangle(img, cv::Rect(0, ty - 40, w, 122), Rgb(20, 20, 30), cv::FILLED);
  FittedText(img, "THE OSCILLATORS", w / 2, ty, w - 24, cv::FONT_HERSHEY_DUPLEX, 1.4,
             Rgb(255, 230, 0), 2);
  FittedText(img, "LIVE  +  LOUD", w / 2, ty + 34, w - 120, cv::FONT_HERSHEY_TRIPLEX, 1.0,
             Rgb(0, 200, 220), 2);
  FittedText(img, "with special guests KILOHERTZ", w / 2, ty + 62, w - 60, cv::FONT_HERSHEY_SIMPLEX,
             0.6, Rgb(255, 255, 255), 1);
  FittedText(img, "SAT 14 JUNE", w / 2, h - 64, w - 100, cv::FONT_HERSHEY_TRIPLEX, 1.1,
             Rgb(255, 255, 255), 2);
  FittedText(img, "DOORS 8PM  -  THE BOILER ROOM  -  12 EUR", w / 2, h - 38, w - 30,
             cv::FONT_HERSHEY_SIMPLEX, 0.5, Rgb(20, 20, 30), 1);
  SmallPrint(img, rng, cv::Rect(16, h - 32, w - 32, 24), 2, Rgb(60, 10, 40), 0.3);
  return img;
}

// 9. A chess problem diagram.
cv::Mat3b Chess(cv::Size size) {
  Rng rng(0x6368657373ULL);
  cv::Mat3b img(size, RgbV(245, 238, 220));
  const int w = size.width;
  FittedText(img, "WHITE TO PLAY, MATE IN 2", w / 2, 38, w - 80, cv::FONT_HERSHEY_COMPLEX, 0.9,
             Rgb(40, 30, 20), 2);
  const int sq = 48, bx = (w - 8 * sq) / 2, by = 56;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c)
      cv::rectangle(img, cv::Rect(bx + c * sq, by + r * sq, sq, sq),
                    (r + c) % 2 ? Rgb(160, 110, 60) : Rgb(238, 215, 170), cv::FILLED);
  cv::rectangle(img, cv::Rect(bx - 2, by - 2, 8 * sq + 4, 8 * sq + 4), Rgb(40, 30, 20), 2);
  for (int i = 0; i < 8; ++i) {
    cv::putText(img, std::string(1, char('a' + i)), {bx + i * sq + sq / 2 - 5, by + 8 * sq + 18},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, Rgb(40, 30, 20), 1, cv::LINE_AA);
    cv::putText(img, std::to_string(8 - i), {bx - 18, by + i * sq + sq / 2 + 6},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, Rgb(40, 30, 20), 1, cv::LINE_AA);
  }
  // Pieces: a disc with the piece letter, white or black.
  struct Piece {
    int col, row;
    char letter;
    bool white;
  };
  std::vector<Piece> pieces = {
      {6, 7, 'K', true},  {3, 7, 'Q', true},  {0, 7, 'R', true},  {5, 5, 'N', true},
      {2, 4, 'B', true},  {5, 6, 'P', true},  {6, 6, 'P', true},  {7, 5, 'P', true},
      {6, 0, 'K', false}, {4, 0, 'R', false}, {1, 2, 'Q', false}, {6, 1, 'P', false},
      {5, 1, 'P', false}, {2, 3, 'N', false}, {7, 2, 'B', false}, {0, 1, 'P', false}};
  for (const Piece& p : pieces) {
    const cv::Point c(bx + p.col * sq + sq / 2, by + p.row * sq + sq / 2);
    cv::circle(img, c, sq / 2 - 6, p.white ? Rgb(252, 252, 248) : Rgb(25, 25, 25), cv::FILLED,
               cv::LINE_AA);
    cv::circle(img, c, sq / 2 - 6, p.white ? Rgb(25, 25, 25) : Rgb(200, 200, 200), 2, cv::LINE_AA);
    CentredText(img, std::string(1, p.letter), c.x, c.y + 9, cv::FONT_HERSHEY_DUPLEX, 0.8,
                p.white ? Rgb(25, 25, 25) : Rgb(252, 252, 248), 2);
  }
  // A move arrow.
  cv::arrowedLine(img, {bx + 3 * sq + sq / 2, by + 7 * sq + sq / 2},
                  {bx + 7 * sq + sq / 2, by + 3 * sq + sq / 2}, Rgb(30, 140, 60), 4, cv::LINE_AA, 0,
                  0.08);
  cv::putText(img, "Problem No. 47  -  from the club championship", {bx, by + 8 * sq + 40},
              cv::FONT_HERSHEY_SIMPLEX, 0.42, Rgb(40, 30, 20), 1, cv::LINE_AA);
  (void)rng;
  Border(img, 5, Rgb(90, 60, 35));
  return img;
}

// 10. A botanical plate: stem, leaves, petals, Latin script, small print.
cv::Mat3b Botanical(cv::Size size) {
  Rng rng(0x626f74ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img(y, x) = Mix(RgbV(243, 234, 210), RgbV(228, 214, 180), Fbm(x / 40.0, y / 40.0, 91u, 3));
  cv::putText(img, "TAB. XII", {w - 90, 30}, cv::FONT_HERSHEY_COMPLEX, 0.6, Rgb(70, 50, 30), 1,
              cv::LINE_AA);
  // Stem.
  std::vector<cv::Point> stem;
  for (int i = 0; i <= 20; ++i) {
    const int y = h * 82 / 100 - i * (h * 55 / 100) / 20;
    stem.push_back({w / 2 + static_cast<int>((Fbm(i / 5.0, 0.3, 7u, 2) - 0.5) * 80), y});
  }
  cv::polylines(img, stem, false, Rgb(60, 100, 40), 4, cv::LINE_AA);
  // Leaves along the stem, alternating sides.
  for (int i = 3; i < 17; i += 3) {
    const cv::Point p = stem[i];
    const int side = (i / 3) % 2 ? 1 : -1;
    const cv::Point c = p + cv::Point(side * 38, -8);
    cv::ellipse(img, c, cv::Size(40, 14), side * -25, 0, 360, Rgb(70, 130, 50), cv::FILLED,
                cv::LINE_AA);
    cv::ellipse(img, c, cv::Size(40, 14), side * -25, 0, 360, Rgb(30, 70, 25), 1, cv::LINE_AA);
    cv::line(img, p, c + cv::Point(side * 36, -16 * 1), Rgb(30, 70, 25), 1, cv::LINE_AA);
  }
  // Flower head: two rings of petals and a seeded centre.
  const cv::Point fc = stem.back();
  for (int k = 0; k < 10; ++k)
    cv::ellipse(img, fc, cv::Size(62, 20), k * 36, 0, 360, Rgb(225, 90, 120), cv::FILLED,
                cv::LINE_AA);
  for (int k = 0; k < 10; ++k)
    cv::ellipse(img, fc, cv::Size(62, 20), k * 36, 0, 360, Rgb(150, 40, 70), 1, cv::LINE_AA);
  for (int k = 0; k < 8; ++k)
    cv::ellipse(img, fc, cv::Size(36, 12), k * 45 + 20, 0, 360, Rgb(245, 170, 190), cv::FILLED,
                cv::LINE_AA);
  cv::circle(img, fc, 15, Rgb(240, 190, 40), cv::FILLED, cv::LINE_AA);
  for (int k = 0; k < 30; ++k)
    cv::circle(img, fc + cv::Point(rng.Int(-11, 11), rng.Int(-11, 11)), 1, Rgb(120, 70, 20),
               cv::FILLED);
  // A detail inset: a seed pod in a circle.
  const cv::Point ic(w / 5, h * 70 / 100);
  cv::circle(img, ic, 38, Rgb(70, 50, 30), 1, cv::LINE_AA);
  cv::ellipse(img, ic, cv::Size(12, 26), 20, 0, 360, Rgb(170, 60, 40), cv::FILLED, cv::LINE_AA);
  cv::putText(img, "fig. 2", {ic.x - 20, ic.y + 54}, cv::FONT_HERSHEY_SCRIPT_SIMPLEX, 0.5,
              Rgb(70, 50, 30), 1, cv::LINE_AA);
  FittedText(img, "Rosa canina", w / 2, h * 89 / 100, w - 90, cv::FONT_HERSHEY_SCRIPT_COMPLEX, 1.4,
             Rgb(60, 40, 25), 2);
  SmallPrint(img, rng, cv::Rect(24, h * 90 / 100, w - 48, h * 8 / 100), 3, Rgb(90, 70, 50), 0.3);
  Border(img, 10, Rgb(250, 246, 236));
  Border(img, 3, Rgb(70, 50, 30));
  return img;
}

// ---------------------------------------------------------------- objects
// The refrigerator's front: freezer and fridge doors, a handle recess, a
// maker's badge and the usual magnets, notes, a photo and a child's drawing.
cv::Mat3b FridgeFront(cv::Size size) {
  Rng rng(0x667269ULL);
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img(y, x) = Mix(RgbV(238, 240, 242), RgbV(214, 218, 222), double(x) / w);
  const int split = h * 33 / 100;
  cv::line(img, {0, split}, {w, split}, Rgb(120, 125, 130), 3, cv::LINE_AA);
  cv::line(img, {0, split + 3}, {w, split + 3}, Rgb(250, 250, 250), 1);
  // Handle recesses along the left edge of each door.
  cv::rectangle(img, cv::Rect(10, split - 90, 12, 70), Rgb(110, 115, 120), cv::FILLED);
  cv::rectangle(img, cv::Rect(10, split + 20, 12, 120), Rgb(110, 115, 120), cv::FILLED);
  cv::putText(img, "FROSTLINE", {w / 2 - 52, 32}, cv::FONT_HERSHEY_DUPLEX, 0.6, Rgb(90, 100, 120),
              1, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(w - 60, 44, 40, 16), Rgb(40, 120, 200), cv::FILLED);
  cv::putText(img, "A++", {w - 55, 57}, cv::FONT_HERSHEY_SIMPLEX, 0.45, Rgb(255, 255, 255), 1,
              cv::LINE_AA);
  // Shopping list note under a red magnet.
  const cv::Rect note(40, split + 30, 80, 96);
  cv::rectangle(img, note, Rgb(255, 240, 120), cv::FILLED);
  static const char* kItems[] = {"milk", "eggs", "bread", "apples", "coffee", "soap"};
  for (int i = 0; i < 6; ++i)
    cv::putText(img, kItems[i], {note.x + 6, note.y + 18 + i * 13}, cv::FONT_HERSHEY_PLAIN, 0.9,
                Rgb(30, 40, 140), 1, cv::LINE_AA);
  cv::circle(img, {note.x + note.width / 2, note.y + 4}, 7, Rgb(220, 30, 30), cv::FILLED,
             cv::LINE_AA);
  // Photo.
  const cv::Rect photo(w - 92, split + 60, 66, 48);
  cv::rectangle(img, photo, Rgb(255, 255, 255), cv::FILLED);
  const cv::Rect inner(photo.x + 4, photo.y + 4, photo.width - 8, photo.height - 14);
  VerticalGradient(img, inner, RgbV(80, 150, 230), RgbV(230, 200, 120));
  cv::circle(img, {inner.x + 20, inner.y + inner.height - 8}, 7, Rgb(200, 70, 60), cv::FILLED,
             cv::LINE_AA);
  cv::circle(img, {inner.x + 38, inner.y + inner.height - 10}, 9, Rgb(60, 90, 200), cv::FILLED,
             cv::LINE_AA);
  cv::rectangle(img, cv::Rect(photo.x + 24, photo.y - 5, 18, 9), Rgb(40, 170, 80), cv::FILLED);
  // Child's drawing: house, sun, stick figure.
  const cv::Rect drawing(36, split + 160, w - 70, 104);
  cv::rectangle(img, drawing, Rgb(255, 255, 255), cv::FILLED);
  cv::circle(img, {drawing.x + drawing.width - 24, drawing.y + 22}, 13, Rgb(250, 200, 0),
             cv::FILLED, cv::LINE_AA);
  for (int k = 0; k < 8; ++k) {
    const cv::Point c(drawing.x + drawing.width - 24, drawing.y + 22);
    static const int dx[] = {20, 14, 0, -14, -20, -14, 0, 14},
                     dy[] = {0, 14, 20, 14, 0, -14, -20, -14};
    cv::line(img, c + cv::Point(dx[k] * 3 / 4, dy[k] * 3 / 4), c + cv::Point(dx[k], dy[k]),
             Rgb(250, 170, 0), 2, cv::LINE_AA);
  }
  const cv::Point hb(drawing.x + 16, drawing.y + drawing.height - 12);
  cv::rectangle(img, cv::Rect(hb.x, hb.y - 40, 50, 40), Rgb(230, 60, 50), 2);
  std::vector<cv::Point> roof = {
      {hb.x - 4, hb.y - 40}, {hb.x + 25, hb.y - 66}, {hb.x + 54, hb.y - 40}};
  cv::polylines(img, roof, true, Rgb(120, 60, 30), 2, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(hb.x + 18, hb.y - 20, 12, 20), Rgb(40, 80, 200), cv::FILLED);
  const cv::Point sf(drawing.x + 100, drawing.y + drawing.height - 40);
  cv::circle(img, sf, 7, Rgb(30, 30, 30), 2, cv::LINE_AA);
  cv::line(img, sf + cv::Point(0, 7), sf + cv::Point(0, 24), Rgb(30, 30, 30), 2, cv::LINE_AA);
  cv::line(img, sf + cv::Point(-10, 14), sf + cv::Point(10, 14), Rgb(30, 30, 30), 2, cv::LINE_AA);
  cv::line(img, sf + cv::Point(0, 24), sf + cv::Point(-7, 34), Rgb(30, 30, 30), 2, cv::LINE_AA);
  cv::line(img, sf + cv::Point(0, 24), sf + cv::Point(7, 34), Rgb(30, 30, 30), 2, cv::LINE_AA);
  cv::line(img, {drawing.x, drawing.y + drawing.height - 10},
           {drawing.x + drawing.width, drawing.y + drawing.height - 10}, Rgb(40, 170, 60), 3);
  cv::circle(img, {drawing.x + 8, drawing.y + 8}, 6, Rgb(40, 90, 220), cv::FILLED, cv::LINE_AA);
  cv::circle(img, {drawing.x + drawing.width - 8, drawing.y + drawing.height - 8}, 6,
             Rgb(240, 140, 20), cv::FILLED, cv::LINE_AA);
  // Letter magnets on the freezer door and a takeaway menu.
  const char letters[] = "SALSA";
  for (int i = 0; i < 5; ++i)
    cv::putText(img, std::string(1, letters[i]),
                {30 + i * 26 + rng.Int(-3, 3), 100 + rng.Int(-6, 6)}, cv::FONT_HERSHEY_DUPLEX, 0.9,
                RandomColour(rng, 30, 220), 3, cv::LINE_AA);
  const cv::Rect menu(w - 96, 100, 70, 60);
  cv::rectangle(img, menu, Rgb(250, 250, 250), cv::FILLED);
  cv::rectangle(img, cv::Rect(menu.x, menu.y, menu.width, 14), Rgb(200, 30, 40), cv::FILLED);
  cv::putText(img, "PIZZA", {menu.x + 12, menu.y + 11}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              Rgb(255, 255, 255), 1, cv::LINE_AA);
  SmallPrint(img, rng, cv::Rect(menu.x + 4, menu.y + 16, menu.width - 8, menu.height - 18), 4,
             Rgb(60, 60, 60), 0.25);
  cv::circle(img, {menu.x + menu.width - 6, menu.y + 4}, 6, Rgb(30, 30, 30), cv::FILLED,
             cv::LINE_AA);
  // Ventilation grille at the bottom.
  for (int i = 0; i < 8; ++i)
    cv::line(img, {30, h - 40 + i * 4}, {w - 30, h - 40 + i * 4}, Rgb(150, 155, 160), 1);
  cv::rectangle(img, cv::Rect(0, 0, w, h), Rgb(170, 175, 180), 2);
  return img;
}

// ---------------------------------------------------------------- materials
// Mild oak floor boards, 2 m x 2 m per tile: low contrast on purpose.
cv::Mat3b FloorWood(cv::Size size) {
  cv::Mat3b img(size, Bgr(0, 0, 0));  // every pixel defined, whatever the design leaves undrawn
  const int w = size.width, h = size.height;
  const int board = w / 10;  // 20 cm boards
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int b = x / board;
      const int offset = static_cast<int>(Hash(b, 0, 5u) % static_cast<std::uint32_t>(h));
      const int seg = ((y + offset) % h) / (h / 2);
      const double tone = Lattice(b, seg, 17u);
      const double grain = Fbm(x / 30.0, y / 3.0, 23u + b, 3);
      Bgr c = Mix(RgbV(176, 136, 96), RgbV(196, 158, 114), tone);
      c = Mix(c, RgbV(160, 120, 84), (grain - 0.5) * 0.6 + 0.15);
      if (x % board == 0 || ((y + offset) % (h / 2)) == 0) c = Mix(c, RgbV(110, 80, 55), 0.5);
      img(y, x) = c;
    }
  return img;
}

}  // namespace

namespace salsa::recipe {

const std::vector<std::string>& PosterNames() {
  static const std::vector<std::string> names = {"travel", "abstract", "chart",     "movie",
                                                 "map",    "calendar", "landscape", "concert",
                                                 "chess",  "botanical"};
  return names;
}

double DesignAspect(const std::string& name) {
  static const std::map<std::string, double> aspect = {{"travel", 0.6 / 0.9},
                                                       {"abstract", 1.0},
                                                       {"chart", 0.9 / 0.6},
                                                       {"movie", 0.6 / 0.9},
                                                       {"map", 1.0 / 0.7},
                                                       {"calendar", 0.7 / 0.9},
                                                       {"landscape", 1.0 / 0.65},
                                                       {"concert", 0.6 / 0.85},
                                                       {"chess", 1.0},
                                                       {"botanical", 0.6 / 0.8},
                                                       {"fridge_front", 198.0 / 512.0},
                                                       {"floor_wood", 1.0}};
  const auto it = aspect.find(name);
  return it == aspect.end() ? 0.0 : it->second;
}

namespace {

cv::Mat3b Draw(const std::string& name, cv::Size size) {
  if (name == "travel") return Travel(size);
  if (name == "abstract") return Abstract(size);
  if (name == "chart") return Chart(size);
  if (name == "movie") return Movie(size);
  if (name == "map") return Map(size);
  if (name == "calendar") return Calendar(size);
  if (name == "landscape") return Landscape(size);
  if (name == "concert") return Concert(size);
  if (name == "chess") return Chess(size);
  if (name == "botanical") return Botanical(size);
  if (name == "fridge_front") return FridgeFront(size);
  if (name == "floor_wood") return FloorWood(size);
  return {};
}

}  // namespace

cv::Mat3b Texture(const std::string& name, cv::Size size) {
  // The designs are laid out for their own aspect: another aspect is drawn at
  // the design's and resized, never drawn out of its frame.
  const double design = DesignAspect(name);
  if (design <= 0.0 || size.width < 1 || size.height < 1) return {};
  const double want = static_cast<double>(size.width) / size.height;
  if (std::abs(want / design - 1.0) < 0.02 && std::max(size.width, size.height) >= 256)
    return Draw(name, size);
  const cv::Size at = design >= 1.0 ? cv::Size(512, static_cast<int>(std::lround(512 / design)))
                                    : cv::Size(static_cast<int>(std::lround(512 * design)), 512);
  cv::Mat3b out;
  cv::resize(Draw(name, at), out, size, 0, 0, cv::INTER_AREA);
  return out;
}

cv::Size ImageSize(double w_m, double h_m) {
  return PosterSize(w_m, h_m);
}

}  // namespace salsa::recipe
