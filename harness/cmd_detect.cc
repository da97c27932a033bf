// `salsa detect IMAGE`: the salient-feature detector on one image, every stage
// written as a picture named after the paper's figure, and features.json.
#include <cstdio>

#include "core/saliency/feature_detector.h"
#include "harness/commands.h"
#include "harness/detect_image.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/io/detect_outputs.h"
#include "harness/output_dir.h"
#include "harness/scenario.h"

namespace salsa::harness {

int RunDetect(const DetectArgs& args) {
  saliency::DetectorOptions options;
  std::vector<std::filesystem::path> inputs = {args.image};
  if (!args.scenario.empty()) {
    options = LoadScenario(args.scenario, args.overrides).detector;
    inputs.push_back(args.scenario);
  } else if (!args.overrides.empty()) {
    throw InputError(
        "--set needs --scenario (the detector settings come from a scenario's detector section)");
  }
  const cv::Mat image = LoadDetectImage(args.image);
  const std::filesystem::path out_dir =
      args.out_dir.empty()
          ? std::filesystem::path("runs") / (args.image.stem().string() + "-detect")
          : args.out_dir;
  const OutputDir out(out_dir, {inputs, DetectOutputNames()});
  ThrowIfInterrupted();
  const saliency::FeatureDetector detector(options);
  saliency::DetectionDebug debug;
  const saliency::DetectionResult result = detector.Detect(image, &debug);
  ThrowIfInterrupted();
  WriteDetectOutputs(image, result, debug, options, out.path(),
                     [&out](const std::filesystem::path& p) {
                       ThrowIfInterrupted();
                       out.Claim(p);
                     });
  std::printf(
      "salsa detect: %d keypoints, %d candidates, %d salient features in %.1f ms; wrote %s\n",
      result.num_keypoints, result.num_candidates, result.num_selected, result.timings.total_ms,
      out.path().c_str());
  return kExitPassed;
}

}  // namespace salsa::harness
