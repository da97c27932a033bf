#include "sim/apartment/image_pool.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "assets/recipe/textures.h"
#include "sim/apartment/procedural_images.h"
#include "sim/errors.h"

namespace salsa::sim::apartment {
namespace {

constexpr const char* kMate = "mate-backgrounds";
constexpr const char* kPlasma = "plasma-workspace-wallpapers";

PoolImage Mate(const std::string& file, const char* kind, const char* tags, const char* licence,
               const char* holder) {
  const std::string stem = file.substr(file.rfind('/') + 1, file.rfind('.') - file.rfind('/') - 1);
  const std::string dir = file.substr(0, file.find('/'));
  return {std::string(kMate) + "/" + dir + "/" + stem,
          kind,
          tags,
          kMate,
          "backgrounds/mate/" + file,
          licence,
          holder};
}

PoolImage Plasma(const std::string& name, const std::string& file, const char* kind,
                 const char* tags) {
  return {std::string(kPlasma) + "/" + name,
          kind,
          tags,
          kPlasma,
          "wallpapers/" + name + "/contents/" + file,
          "GPL-2+",
          "2014 KDE Visual Design Group"};
}

std::vector<PoolImage> Build() {
  const char* gpl = "GPL-2+";
  std::vector<PoolImage> p = {
      Mate("abstract/Arc-Colors-Transparent-Wallpaper.png", "artwork", "low_texture", gpl,
           "no copyright line; distributed under the package's licence"),
      Mate("abstract/Elephants.jpg", "artwork", "busy", gpl, "2020 Wyng Stancikaite"),
      Mate("abstract/Flow.png", "artwork", "low_texture", gpl,
           "2008 Daniel Galleguillos, Hylke Bons"),
      Mate("abstract/Gulp.png", "artwork", "", gpl, "2008 Daniel Galleguillos, Hylke Bons"),
      Mate("abstract/Silk.png", "artwork", "low_texture", gpl, "2008 Patryk Zawadzki"),
      Mate("abstract/Spring.png", "artwork", "low_texture", gpl, "2008 Patryk Zawadzki"),
      Mate("abstract/Waves.png", "artwork", "low_texture", gpl, "2008 Patryk Zawadzki"),
      Mate("desktop/Float-into-MATE.png", "artwork", "", gpl,
           "2013 Francois Vogelweith, 2014 Joseph Krieger"),
      Mate("desktop/GreenTraditional.jpg", "artwork", "repetitive", gpl, "2012 l0r4n0n"),
      Mate("desktop/MATE-Stripes-Dark.png", "artwork", "dark repetitive", gpl, "2014 Adam Erdman"),
      Mate("desktop/MATE-Stripes-Light.png", "artwork", "repetitive", gpl, "2014 Adam Erdman"),
      Mate("desktop/Stripes.png", "artwork", "repetitive", gpl, "2010 Jakub Steiner"),
      Mate("desktop/Ubuntu-Mate-Cold-no-logo.png", "artwork", "low_texture", "CC-BY-SA-4.0",
           "2014 Goce Mitevski"),
      Mate("desktop/Ubuntu-Mate-Dark-no-logo.png", "artwork", "dark low_texture", "CC-BY-SA-4.0",
           "2014 Goce Mitevski"),
      Mate("desktop/Ubuntu-Mate-Radioactive-no-logo.png", "artwork", "low_texture", "CC-BY-SA-4.0",
           "2014 Goce Mitevski"),
      Mate("desktop/Ubuntu-Mate-Warm-no-logo.png", "artwork", "low_texture", "CC-BY-SA-4.0",
           "2014 Goce Mitevski"),
      Mate("nature/Aqua.jpg", "photograph", "", gpl, "2008 Charles Barbin"),
      Mate("nature/Blinds.jpg", "photograph", "repetitive", gpl,
           "2008 Lennart Poettering, Andrea Cimitan"),
      Mate("nature/Dune.jpg", "photograph", "low_texture", gpl,
           "2007 Marco Cogoni, 2008 Hylke Bons"),
      Mate("nature/FreshFlower.jpg", "photograph", "", gpl, "2005 Jens Ansorg"),
      Mate("nature/Garden.jpg", "photograph", "busy", gpl, "2008 Charles Barbin"),
      Mate("nature/GreenMeadow.jpg", "photograph", "", gpl,
           "2005 Timothy Schellhase, 2008 Lapo Calamandrei"),
      Mate("nature/LadyBird.jpg", "photograph", "", gpl, "2008 Charles Barbin"),
      Mate("nature/RainDrops.jpg", "photograph", "busy", gpl, "2008 blackcombwhistler07"),
      Mate("nature/Storm.jpg", "photograph", "dark", gpl, "2008 Sergey Nazarov"),
      Mate("nature/TwoWings.jpg", "photograph", "", gpl, "2008 Charles Barbin, Hylke Bons"),
      Mate("nature/Wood.jpg", "photograph", "busy", gpl, "2008 Jean-Francois Fortin Tam"),
      Mate("nature/YellowFlower.jpg", "photograph", "", gpl, "2008 Charles Barbin"),
      Plasma("Autumn", "images/2560x1600.jpg", "photograph", "busy"),
      Plasma("BytheWater", "images/2560x1600.jpg", "photograph", ""),
      Plasma("ColdRipple", "images/2560x1600.jpg", "photograph", "low_texture"),
      Plasma("ColorfulCups", "images/2560x1600.jpg", "photograph", "busy"),
      Plasma("DarkestHour", "images/2560x1600.jpg", "photograph", "dark"),
      Plasma("EveningGlow", "images/2560x1600.jpg", "photograph", ""),
      Plasma("FallenLeaf", "images/2560x1600.jpg", "photograph", "busy"),
      Plasma("Grey", "images/2560x1600.jpg", "photograph", "low_texture"),
      Plasma("Kite", "images/2560x1600.jpg", "photograph", ""),
      Plasma("OneStandsOut", "images/2560x1600.jpg", "photograph", ""),
      Plasma("PastelHills", "images/3200x2000.jpg", "photograph", "low_texture"),
      Plasma("Path", "images/2560x1600.jpg", "photograph", "busy"),
      Plasma("summer_1am", "images/2560x1600.jpg", "photograph", "dark"),
      Plasma("FlyingKonqui", "images/2560x1600.png", "artwork", ""),
      Plasma("Flow", "images_dark/720x1440.jpg", "artwork", "dark"),
      Plasma("Honeywave", "images/1080x1920.jpg", "artwork", "repetitive"),
      Plasma("Shell", "images/720x1440.jpg", "artwork", ""),
  };
  for (const std::string& name : recipe::PosterNames()) {
    p.push_back(
        {"recipe/" + name, "recipe", "", "", "", "project", "salsa (assets/recipe/textures.cc)"});
  }
  for (const std::string& family : ProceduralFamilies()) {
    for (int v = 0; v < 3; ++v) {
      p.push_back({"procedural/" + family + "_" + std::to_string(v), "procedural",
                   ProceduralTags(family), "", "", "project",
                   "salsa (sim/apartment/procedural_images.cc)"});
    }
  }
  return p;
}

// The weights of a 1-D area resampling: output pixel i averages the source
// interval [i * scale, (i + 1) * scale), each source pixel weighted by its overlap.
struct Tap {
  int first = 0;
  std::vector<double> w;
};
std::vector<Tap> AreaTaps(int src, int dst) {
  const double scale = static_cast<double>(src) / dst;
  std::vector<Tap> taps(dst);
  for (int i = 0; i < dst; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    Tap& t = taps[i];
    t.first = static_cast<int>(a);
    for (int k = t.first; k < src && k < b; ++k)
      t.w.push_back((std::min(b, k + 1.0) - std::max(a, static_cast<double>(k))) / scale);
  }
  return taps;
}

// Area resampling in plain double arithmetic (no SIMD dispatch, so the same
// pixels on every x86-64 machine), rounded to the nearest level.
cv::Mat3b AreaResize(const cv::Mat3b& src, cv::Size size) {
  const auto tx = AreaTaps(src.cols, size.width), ty = AreaTaps(src.rows, size.height);
  std::vector<double> rows(static_cast<std::size_t>(src.rows) * size.width * 3);
  for (int y = 0; y < src.rows; ++y)
    for (int x = 0; x < size.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (std::size_t k = 0; k < tx[x].w.size(); ++k)
          v += tx[x].w[k] * src(y, tx[x].first + static_cast<int>(k))[c];
        rows[(static_cast<std::size_t>(y) * size.width + x) * 3 + c] = v;
      }
  cv::Mat3b out(size);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (std::size_t k = 0; k < ty[y].w.size(); ++k)
          v += ty[y].w[k] * rows[((ty[y].first + k) * size.width + x) * 3 + c];
        out(y, x)[c] = static_cast<uchar>(std::clamp(std::floor(v + 0.5), 0.0, 255.0));
      }
  return out;
}

// Centre crop of `img` to the aspect of `size`, then area resampling.
cv::Mat3b Fit(const cv::Mat3b& img, cv::Size size) {
  const double want = static_cast<double>(size.width) / size.height;
  cv::Rect roi(0, 0, img.cols, img.rows);
  if (static_cast<double>(img.cols) / img.rows > want) {
    roi.width = std::max(1, static_cast<int>(img.rows * want));
    roi.x = (img.cols - roi.width) / 2;
  } else {
    roi.height = std::max(1, static_cast<int>(img.cols / want));
    roi.y = (img.rows - roi.height) / 2;
  }
  return AreaResize(img(roi).clone(), size);
}

// A PNG's bytes without its iCCP chunk (a colour profile we do not use, and
// one libpng warns about on stderr for five of the MATE images).
std::vector<uchar> PngWithoutIccp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<uchar> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 8) return b;
  std::vector<uchar> out(b.begin(), b.begin() + 8);
  std::size_t at = 8;
  while (at + 12 <= b.size()) {
    const std::size_t len = (std::size_t{b[at]} << 24) | (std::size_t{b[at + 1]} << 16) |
                            (std::size_t{b[at + 2]} << 8) | b[at + 3];
    if (at + 12 + len > b.size()) return b;  // not a PNG we understand: leave it to the decoder
    if (std::memcmp(&b[at + 4], "iCCP", 4) != 0)
      out.insert(out.end(), b.begin() + at, b.begin() + at + 12 + len);
    at += 12 + len;
  }
  return out;
}

}  // namespace

const std::vector<PoolImage>& ImagePool() {
  static const std::vector<PoolImage> pool = Build();
  return pool;
}

std::vector<std::string> ImagePackages() {
  return {kMate, kPlasma};
}

void CheckImagePackages(const std::filesystem::path& image_root) {
  for (const PoolImage& p : ImagePool()) {
    if (!p.Real()) continue;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(image_root / p.file, ec)) {
      throw EnvironmentError("the image package '" + p.package + "' is not installed (" +
                             (image_root / p.file).string() +
                             " is missing); install it with: apt-get install " + p.package +
                             " (scripts/install_deps.sh installs it)");
    }
  }
}

cv::Mat3b LoadPoolImage(const PoolImage& image, const std::filesystem::path& image_root,
                        cv::Size size) {
  if (image.kind == "recipe") return recipe::Texture(image.id.substr(7), size);
  if (image.kind == "procedural") {
    const std::string rest = image.id.substr(11);
    const auto us = rest.rfind('_');
    return DrawProcedural(rest.substr(0, us), std::stoi(rest.substr(us + 1)), size);
  }
  const std::filesystem::path file = image_root / image.file;
  // JPEG decodes at 1/2 or 1/4 scale directly (far faster); keep at least the target size.
  int flag = cv::IMREAD_COLOR;
  const bool jpeg = file.extension() == ".jpg";
  cv::Mat3b img;
  if (jpeg) {
    img = cv::imread(file.string(), cv::IMREAD_REDUCED_COLOR_4);
    if (!img.empty() && std::min(img.cols, img.rows) < std::min(size.width, size.height))
      img.release();
    if (img.empty()) img = cv::imread(file.string(), cv::IMREAD_REDUCED_COLOR_2);
    if (!img.empty() && std::min(img.cols, img.rows) < std::min(size.width, size.height))
      img.release();
  }
  if (img.empty() && file.extension() == ".png") img = cv::imdecode(PngWithoutIccp(file), flag);
  if (img.empty()) img = cv::imread(file.string(), flag);
  if (img.empty()) {
    throw EnvironmentError(file.string() + ": cannot read this image of package '" + image.package +
                           "' (reinstall it: apt-get install --reinstall " + image.package + ")");
  }
  return Fit(img, size);
}

}  // namespace salsa::sim::apartment
