#include "tests/harness/test_inputs_util.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "tests/harness/cli_test_util.h"

namespace salsa::harness::testing {

std::string QuickBoxScenario(const std::string& scene, const std::string& extra_waypoints) {
  return "scene: " + scene + R"(
seed: 3
robot:
  start: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
path:
  - [3.0, 1.0]
  - [3.0, 3.0]
)" + extra_waypoints +
         R"(camera: {width_px: 320, height_px: 240}
thresholds:
  odometry_final_position_error_m: {max: 100}
)";
}

void WriteQuickBoxRun(const std::filesystem::path& dir) {
  std::ofstream(dir / "room.xml") << BoxRoomScene();
  std::ofstream(dir / "s.yaml") << QuickBoxScenario();
}

void WriteTestImage(const std::filesystem::path& file, int width, int height) {
  cv::Mat img(height, width, CV_8UC3);
  cv::randu(img, cv::Scalar::all(90), cv::Scalar::all(140));
  cv::RNG rng(7);
  const int n = std::max(4, width * height / 40000);
  for (int i = 0; i < n; ++i) {
    const cv::Point a(rng.uniform(0, width), rng.uniform(0, height));
    const cv::Point b = a + cv::Point(rng.uniform(8, 60), rng.uniform(8, 60));
    cv::rectangle(img, a, b,
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)),
                  cv::FILLED);
  }
  if (!cv::imwrite(file.string(), img)) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace salsa::harness::testing
