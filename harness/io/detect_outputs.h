// The stage images of one detection, each named after the paper's figure, and
// features.json: what `salsa detect IMAGE --out DIR` writes.
//
//   fig02_candidates.png              2×2: (a) SIFT keypoints and cluster regions, (b) filled
//                                     contours, (c) visual-feature candidates, (d) background
// Every figure from fig03 to fig15 is the stage map with a caption strip on top
// (what it shows, the paper's figure number, the options behind it) and a
// colour bar below (its values: 0–1, hue 0–360°, S and V 0–255), so it is
// taller (and may be wider) than the image; the map itself is unchanged
// (StageFigure, stage_figure.h).
//
//   fig03_hsv_{h,s,v}.png             hue (0–359° as 0–255; undefined hue black), S, V
//   fig05_uniformity_feature_hue.png        Eq. 1, feature candidates, H
//   fig06a_uniformity_feature_sat.png       Eq. 1, feature candidates, S
//   fig06b_uniformity_feature_val.png       Eq. 1, feature candidates, V
//   fig08_uniformity_background_hue.png     Eq. 2, background candidates, H
//   fig09a_uniformity_background_sat.png    Eq. 2, background candidates, S
//   fig09b_uniformity_background_val.png    Eq. 2, background candidates, V
//   fig10_uniformity_combined.png     Eq. 3
//   fig12_entropy_{h,s,v}.png         Eq. 4 per channel
//   fig13_entropy_combined.png        §3.2
//   fig14_saliency.png                §4.1, grey 0–255
//   fig15_selected.png                candidates on the saliency map: green kept, red dropped,
//                                     labelled s_in/s_out r=ratio, the thresholds in the caption
//   fig16_panel.png                   camera | saliency | detected features
//   features.json                     funnel counts, stage timings, every feature (bbox,
//                                     contour, keypoint count, s_in, s_out, ratio) and candidate
#pragma once

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::harness {

// Writes every file above into out_dir (created if missing). Each file is written
// to NAME.tmp in out_dir and renamed, so none is ever half-written.
// bgr: the image given to Detect (CV_8UC3, or CV_8UC1/CV_8UC4, converted);
// debug: the DetectionDebug filled by that same Detect call; options: that
// detector's options (the captions quote its thresholds).
// before_each (when given) is called with each file's path before it is drawn
// and written: it may throw (salsa polls Ctrl-C there, and records the file).
// Throws std::invalid_argument when debug was not filled or does not match the
// image's size, EnvironmentError (harness/errors.h) naming the folder or file
// when creating or writing it fails.
void WriteDetectOutputs(const cv::Mat& bgr, const saliency::DetectionResult& result,
                        const saliency::DetectionDebug& debug,
                        const saliency::DetectorOptions& options,
                        const std::filesystem::path& out_dir,
                        const std::function<void(const std::filesystem::path&)>& before_each = {});

// The names of the files above, in the order they are written.
const std::vector<std::string>& DetectOutputNames();

}  // namespace salsa::harness
