#include "harness/io/detect_outputs.h"

#include "harness/errors.h"
#include "harness/io/atomic_file.h"
#include "harness/io/selection_figure.h"
#include "harness/io/stage_captions.h"
#include "harness/io/stage_figure.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using saliency::DetectionDebug;
using saliency::DetectionResult;

const cv::Scalar kGreen(60, 220, 60), kYellow(0, 220, 255), kCyan(255, 220, 0);

// A [0, 1] CV_32F map as grey 0–255.
cv::Mat Grey(const cv::Mat& map01) {
  cv::Mat out;
  map01.convertTo(out, CV_8U, 255.0);
  return out;
}

cv::Mat Bgr(const cv::Mat& grey) {
  cv::Mat out;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  return out;
}

void Label(cv::Mat& img, const std::string& text) {
  cv::putText(img, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3);
  cv::putText(img, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1);
}

void Outline(cv::Mat& img, const cv::Mat& mask, const cv::Scalar& colour, int thickness = 2) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(img, contours, -1, colour, thickness);
}

cv::Mat Masked(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat out = cv::Mat::zeros(bgr.size(), bgr.type());
  bgr.copyTo(out, mask);
  return out;
}

// Fig. 2: (a) keypoints and clusters, (b) contours, (c) feature and (d) background candidates.
cv::Mat CandidatesPanel(const cv::Mat& bgr, const saliency::Candidates& c) {
  cv::Mat a;
  cv::drawKeypoints(bgr, c.keypoints, a, kYellow);
  Outline(a, c.cluster_mask, kGreen);
  Label(a, "(a) SIFT keypoints, clusters: " + std::to_string(c.num_clusters));
  cv::Mat b = bgr.clone();
  Outline(b, c.contour_mask, kCyan);
  Label(b, "(b) contours: " + std::to_string(c.num_contours));
  cv::Mat cc = Masked(bgr, c.feature_mask);
  Label(cc, "(c) visual feature candidates: " + std::to_string(c.regions.size()));
  cv::Mat d = Masked(bgr, c.feature_mask == 0);
  Label(d, "(d) background candidates");
  cv::Mat top, bottom, out;
  cv::hconcat(a, b, top);
  cv::hconcat(cc, d, bottom);
  cv::vconcat(top, bottom, out);
  return out;
}

cv::Mat HueImage(const DetectionDebug& d) {
  cv::Mat out;
  d.hue_deg.convertTo(out, CV_8U, 255.0 / 360.0);
  out.setTo(0, d.hue_defined == 0);
  return out;
}

cv::Mat FeaturesImage(const cv::Mat& bgr, const DetectionResult& r) {
  cv::Mat out = bgr.clone();
  for (const auto& f : r.features) {
    cv::polylines(out, f.contour, true, kGreen, 2);
    cv::rectangle(out, f.bbox, kYellow, 1);
    for (const auto& k : f.keypoints) cv::circle(out, k.pt, 2, kYellow, cv::FILLED);
  }
  return out;
}

nlohmann::json Box(const cv::Rect& b) {
  return {{"x", b.x}, {"y", b.y}, {"width", b.width}, {"height", b.height}};
}

std::string FeaturesJson(const cv::Mat& bgr, const DetectionResult& r) {
  nlohmann::json j;
  j["image"] = {{"width", bgr.cols}, {"height", bgr.rows}};
  j["funnel"] = {{"num_keypoints", r.num_keypoints},
                 {"num_candidates", r.num_candidates},
                 {"num_selected", r.num_selected}};
  const auto& t = r.timings;
  j["timings_ms"] = {{"sift", t.sift_ms},
                     {"clusters", t.clusters_ms},
                     {"contours", t.contours_ms},
                     {"components", t.components_ms},
                     {"hsv", t.hsv_ms},
                     {"uniformity", t.uniformity_ms},
                     {"entropy", t.entropy_ms},
                     {"saliency", t.saliency_ms},
                     {"selection", t.selection_ms},
                     {"total", t.total_ms}};
  j["features"] = nlohmann::json::array();
  for (const auto& f : r.features) {
    nlohmann::json contour = nlohmann::json::array();
    for (const auto& p : f.contour) contour.push_back({p.x, p.y});
    j["features"].push_back({{"bbox", Box(f.bbox)},
                             {"contour", contour},
                             {"num_keypoints", f.keypoints.size()},
                             {"s_in", f.s_in},
                             {"s_out", f.s_out},
                             {"ratio", f.ratio},
                             {"candidate_index", f.candidate_index}});
  }
  j["candidates"] = nlohmann::json::array();
  for (const auto& c : r.candidates) {
    j["candidates"].push_back({{"bbox", Box(c.bbox)},
                               {"area_px", c.area_px},
                               {"s_in", c.s_in},
                               {"s_out", c.s_out},
                               {"ratio", c.ratio},
                               {"surround_frac", c.surround_frac},
                               {"selected", c.selected}});
  }
  return j.dump(2) + "\n";
}

cv::Mat AsBgr(const cv::Mat& image) {
  if (image.type() == CV_8UC3) return image;
  cv::Mat out;
  if (image.type() == CV_8UC1) {
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  } else {
    throw std::invalid_argument(
        "WriteDetectOutputs: the image must be CV_8UC1, CV_8UC3 or CV_8UC4");
  }
  return out;
}

}  // namespace

const std::vector<std::string>& DetectOutputNames() {
  static const std::vector<std::string> names = {"fig02_candidates.png",
                                                 "fig03_hsv_h.png",
                                                 "fig03_hsv_s.png",
                                                 "fig03_hsv_v.png",
                                                 "fig05_uniformity_feature_hue.png",
                                                 "fig06a_uniformity_feature_sat.png",
                                                 "fig06b_uniformity_feature_val.png",
                                                 "fig08_uniformity_background_hue.png",
                                                 "fig09a_uniformity_background_sat.png",
                                                 "fig09b_uniformity_background_val.png",
                                                 "fig10_uniformity_combined.png",
                                                 "fig12_entropy_h.png",
                                                 "fig12_entropy_s.png",
                                                 "fig12_entropy_v.png",
                                                 "fig13_entropy_combined.png",
                                                 "fig14_saliency.png",
                                                 "fig15_selected.png",
                                                 "fig16_panel.png",
                                                 "features.json"};
  return names;
}

void WriteDetectOutputs(const cv::Mat& image, const DetectionResult& result,
                        const DetectionDebug& debug, const saliency::DetectorOptions& options,
                        const fs::path& out_dir,
                        const std::function<void(const fs::path&)>& before_each) {
  if (debug.saliency.empty() || debug.candidates.feature_mask.empty()) {
    throw std::invalid_argument(
        "WriteDetectOutputs: the DetectionDebug is empty; pass it to FeatureDetector::Detect");
  }
  const cv::Mat bgr = AsBgr(image);
  if (debug.saliency.size() != bgr.size()) {
    throw std::invalid_argument("WriteDetectOutputs: the DetectionDebug is for another image size");
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw EnvironmentError(out_dir.string() + ": cannot create the output folder (" +
                           (ec ? ec.message() : std::string("a file of that name is in the way")) +
                           ")");
  }
  // Each picture is drawn only when its turn comes (before_each may stop the command).
  const auto write = [&](const std::string& name, const std::function<cv::Mat()>& draw) {
    if (before_each) before_each(out_dir / name);
    WriteImageAtomically(out_dir / name, draw());
  };
  const auto stage = [&](const std::string& name, const cv::Mat& picture,
                         const StageCaption& caption) {
    write(name, [&] { return StageFigure(picture, caption); });
  };
  write("fig02_candidates.png", [&] { return CandidatesPanel(bgr, debug.candidates); });
  const auto& o = options;
  stage("fig03_hsv_h.png", HueImage(debug), HsvCaption(0, o));
  stage("fig03_hsv_s.png", debug.sat, HsvCaption(1, o));
  stage("fig03_hsv_v.png", debug.val, HsvCaption(2, o));
  stage("fig05_uniformity_feature_hue.png", Grey(debug.uniformity_feature[0]),
        UniformityCaption(true, 0, o));
  stage("fig06a_uniformity_feature_sat.png", Grey(debug.uniformity_feature[1]),
        UniformityCaption(true, 1, o));
  stage("fig06b_uniformity_feature_val.png", Grey(debug.uniformity_feature[2]),
        UniformityCaption(true, 2, o));
  stage("fig08_uniformity_background_hue.png", Grey(debug.uniformity_background[0]),
        UniformityCaption(false, 0, o));
  stage("fig09a_uniformity_background_sat.png", Grey(debug.uniformity_background[1]),
        UniformityCaption(false, 1, o));
  stage("fig09b_uniformity_background_val.png", Grey(debug.uniformity_background[2]),
        UniformityCaption(false, 2, o));
  stage("fig10_uniformity_combined.png", Grey(debug.uniformity_combined),
        CombinedUniformityCaption());
  for (int ch = 0; ch < 3; ++ch) {
    stage(std::string("fig12_entropy_") + "hsv"[ch] + ".png", Grey(debug.entropy[ch]),
          EntropyCaption(ch, o, bgr.cols));
  }
  stage("fig13_entropy_combined.png", Grey(debug.entropy_combined), CombinedEntropyCaption());
  stage("fig14_saliency.png", Grey(debug.saliency), SaliencyCaption());
  write("fig15_selected.png", [&] { return DrawSelectionFigure(result, debug.saliency, options); });
  write("fig16_panel.png", [&] {
    cv::Mat camera = bgr.clone(), sal = Bgr(Grey(debug.saliency)),
            found = FeaturesImage(bgr, result);
    Label(camera, "camera");
    Label(sal, "saliency");
    Label(found, "detected: " + std::to_string(result.num_selected));
    cv::Mat panel;
    cv::hconcat(std::vector<cv::Mat>{camera, sal, found}, panel);
    return panel;
  });
  if (before_each) before_each(out_dir / "features.json");
  WriteFileAtomically(out_dir / "features.json", FeaturesJson(bgr, result));
}

}  // namespace salsa::harness
