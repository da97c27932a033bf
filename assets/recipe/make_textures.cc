// Writes every texture of the three-room scene (assets/recipe/textures.cc):
//
//   cmake --build build --target salsa_make_textures && build/assets/salsa_make_textures assets/
//
// writes assets/posters/*.png, assets/objects/*.png and assets/materials/*.png.
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "assets/recipe/textures.h"

namespace {

bool Write(const std::filesystem::path& path, const cv::Mat3b& img) {
  std::filesystem::create_directories(path.parent_path());
  const bool ok = cv::imwrite(path.string(), img, {cv::IMWRITE_PNG_COMPRESSION, 9});
  std::printf("%s %s (%dx%d)\n", ok ? "wrote" : "FAILED", path.string().c_str(), img.cols,
              img.rows);
  return ok;
}

cv::Mat3b T(const std::string& name, cv::Size size) {
  return salsa::recipe::Texture(name, size);
}
cv::Size P(double w_m, double h_m) {
  return salsa::recipe::ImageSize(w_m, h_m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr,
                 "usage: %s ASSETS_DIR   (writes posters/, objects/, materials/ under it)\n",
                 argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  // Physical sizes (width, height in metres) match the poster boxes in
  // scenes/three_rooms/scene.xml.
  bool ok = true;
  ok &= Write(out / "posters/travel.png", T("travel", P(0.6, 0.9)));
  ok &= Write(out / "posters/abstract.png", T("abstract", P(0.8, 0.8)));
  ok &= Write(out / "posters/chart.png", T("chart", P(0.9, 0.6)));
  ok &= Write(out / "posters/movie.png", T("movie", P(0.6, 0.9)));
  ok &= Write(out / "posters/map.png", T("map", P(1.0, 0.7)));
  ok &= Write(out / "posters/calendar.png", T("calendar", P(0.7, 0.9)));
  ok &= Write(out / "posters/landscape.png", T("landscape", P(1.0, 0.65)));
  ok &= Write(out / "posters/concert.png", T("concert", P(0.6, 0.85)));
  ok &= Write(out / "posters/chess.png", T("chess", P(0.7, 0.7)));
  ok &= Write(out / "posters/botanical.png", T("botanical", P(0.6, 0.8)));
  ok &= Write(out / "objects/fridge_front.png", T("fridge_front", cv::Size(198, 512)));
  ok &= Write(out / "materials/floor_wood.png", T("floor_wood", cv::Size(512, 512)));
  return ok ? 0 : 1;
}
