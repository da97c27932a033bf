#include "harness/io/ros_map_writer.h"

#include <cassert>

#include "harness/io/atomic_file.h"
#include "harness/io/number_format.h"

namespace salsa::harness {

std::string FormatRosPgm(const cv::Mat& image) {
  assert(image.type() == CV_8UC1);
  std::string out =
      "P5\n" + std::to_string(image.cols) + " " + std::to_string(image.rows) + "\n255\n";
  out.reserve(out.size() + image.total());
  for (int r = image.rows - 1; r >= 0; --r) {
    const uchar* row = image.ptr<uchar>(r);
    out.append(reinterpret_cast<const char*>(row), image.cols);
  }
  return out;
}

std::string FormatRosMapYaml(const std::string& image_file, const RosMapGeometry& g) {
  assert(g.resolution_m > 0.0);
  return "image: " + image_file + "\n" +                         //
         "resolution: " + FormatNumber(g.resolution_m) + "\n" +  //
         "origin: [" + FormatNumber(g.origin_x_m) + ", " + FormatNumber(g.origin_y_m) + ", 0.0]\n" +
         "negate: 0\n"
         "occupied_thresh: 0.65\n"
         "free_thresh: 0.196\n"
         "mode: trinary\n";
}

void WriteRosMap(const std::filesystem::path& yaml_path, const cv::Mat& image,
                 const RosMapGeometry& geometry) {
  std::filesystem::path pgm_path = yaml_path;
  pgm_path.replace_extension(".pgm");
  WriteFileAtomically(pgm_path, FormatRosPgm(image));
  WriteFileAtomically(yaml_path, FormatRosMapYaml(pgm_path.filename().string(), geometry));
}

}  // namespace salsa::harness
