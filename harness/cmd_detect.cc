// `salsa detect IMAGE`: the salient-feature detector on one image, every stage
// written as a picture named after the paper's figure, and features.json.
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>

#include "core/saliency/feature_detector.h"
#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/io/detect_outputs.h"
#include "harness/scenario.h"

namespace salsa::harness {

int RunDetect(const DetectArgs& args) {
  saliency::DetectorOptions options;
  if (!args.scenario.empty()) {
    options = LoadScenario(args.scenario, args.overrides).detector;
  } else if (!args.overrides.empty()) {
    throw InputError("--set needs --scenario (the detector settings come from a scenario's detector section)");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(args.image, ec)) {
    throw InputError(args.image.string() + ": no such image file");
  }
  const cv::Mat image = cv::imread(args.image.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw InputError(args.image.string() + ": not a readable image (PNG, JPEG, ...)");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw InputError(fmt::format("{}: needs an 8-bit grey, BGR or BGRA image, got depth {} with {} channels",
                                 args.image.string(), image.depth(), image.channels()));
  }
  const saliency::FeatureDetector detector(options);
  saliency::DetectionDebug debug;
  const saliency::DetectionResult result = detector.Detect(image, &debug);
  const std::filesystem::path out =
      args.out_dir.empty() ? std::filesystem::path("runs") / (args.image.stem().string() + "-detect") : args.out_dir;
  try {
    WriteDetectOutputs(image, result, debug, options, out);
  } catch (const std::runtime_error& e) {
    throw EnvironmentError(e.what());
  }
  std::printf("salsa detect: %d keypoints, %d candidates, %d salient features in %.1f ms; wrote %s\n",
              result.num_keypoints, result.num_candidates, result.num_selected, result.timings.total_ms,
              out.c_str());
  return kExitPassed;
}

}  // namespace salsa::harness
