#include "harness/io/stage_figure.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "harness/io/caption_strip.h"
#include "harness/io/selection_figure.h"
#include "harness/io/stage_captions.h"

namespace salsa::harness {
namespace {

int DarkPixels(const cv::Mat& img) {
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey < 100);
}

cv::Mat Ramp(int w, int h) {
  cv::Mat m(h, w, CV_8U);
  for (int x = 0; x < w; ++x) m.col(x).setTo(x * 255 / (w - 1));
  return m;
}

TEST(StageFigure, TheCaptionIsOnTopThePictureUnchangedBelowItAndTheBarUnder) {
  const cv::Mat pic = Ramp(320, 120);
  const StageCaption c = SaliencyCaption();
  const cv::Mat f = StageFigure(pic, c);
  const int strip = CaptionStripHeight(static_cast<int>(c.lines.size()));
  ASSERT_EQ(f.type(), CV_8UC3);
  EXPECT_EQ(f.rows, strip + pic.rows + kBarStripPx);
  EXPECT_GE(f.cols, pic.cols);
  EXPECT_GT(DarkPixels(f(cv::Rect(0, 0, f.cols, strip))), 100);  // the title has text
  cv::Mat body, expected;
  cv::cvtColor(f(cv::Rect(0, strip, pic.cols, pic.rows)), body, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(body, pic, cv::NORM_INF), 0.0);  // the map itself is unchanged
  EXPECT_GT(DarkPixels(f(cv::Rect(0, strip + pic.rows, f.cols, kBarStripPx))),
            50);  // the bar and its labels
}

TEST(StageFigure, ANarrowPictureGetsAFigureWideEnoughForItsCaption) {
  const StageCaption c = UniformityCaption(true, 0, saliency::DetectorOptions{});
  const cv::Mat f = StageFigure(Ramp(80, 60), c);
  EXPECT_GE(f.cols, CaptionStripWidth(c.title, c.lines));
  EXPECT_GT(f.cols, 80);
}

TEST(StageFigure, CaptionsNameThePaperFigureAndTheOptions) {
  saliency::DetectorOptions o;
  o.min_saturation_for_hue = 42;
  const StageCaption hue = HsvCaption(0, o);
  EXPECT_NE(hue.title.find("Fig. 3"), std::string::npos);
  EXPECT_NE(hue.lines[1].find("S < 42"), std::string::npos);
  EXPECT_DOUBLE_EQ(hue.scale.hi, 360.0);
  EXPECT_EQ(HsvCaption(1, o).scale.hi, 255.0);
  EXPECT_NE(UniformityCaption(false, 2, o).title.find("Fig. 9b"), std::string::npos);
  EXPECT_NE(UniformityCaption(true, 0, o).title.find("Eq. 1"), std::string::npos);
  EXPECT_NE(EntropyCaption(1, o, 640).title.find("Fig. 12"), std::string::npos);
}

TEST(SelectionFigure, TheCaptionExplainsTheNumbersAndQuotesTheThresholds) {
  saliency::DetectorOptions o;
  o.min_contrast_ratio = 1.75, o.min_saliency = 0.07;
  saliency::DetectionResult r;
  r.num_candidates = 4, r.num_selected = 1;
  const StageCaption c = SelectionCaption(r, o);
  std::string all = c.title;
  for (const auto& l : c.lines) all += "\n" + l;
  EXPECT_NE(all.find("Fig. 15"), std::string::npos);
  EXPECT_NE(all.find("s_in/s_out"), std::string::npos);
  EXPECT_NE(all.find("1.75 x s_out"), std::string::npos);
  EXPECT_NE(all.find("0.07"), std::string::npos);
  EXPECT_NE(all.find("4 candidates, 1 kept"), std::string::npos);
}

TEST(SelectionFigure, LabelsShowTheRatioAndCapAnEmptyRing) {
  saliency::ScoredCandidate c;
  c.s_in = 0.26, c.s_out = 0.1, c.ratio = 2.6;
  EXPECT_EQ(CandidateLabel(c), "0.26/0.10 r=2.6");
  c.s_out = 0.0, c.ratio = 0.26 / saliency::kMinRingSaliency;
  EXPECT_EQ(CandidateLabel(c), "0.26/0.00 r>99");
}

TEST(SelectionFigure, LabelsOfCandidatesWithTheSameBoxDoNotOverlap) {
  const std::vector<cv::Rect> boxes(3, cv::Rect(100, 80, 60, 40));
  const std::vector<cv::Size> sizes(3, cv::Size(90, 16));
  const auto placed = PlaceCandidateLabels(boxes, sizes, {320, 240});
  ASSERT_EQ(placed.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(placed[i] & cv::Rect(0, 0, 320, 240), placed[i]);
    for (size_t j = i + 1; j < 3; ++j) EXPECT_TRUE((placed[i] & placed[j]).empty()) << i << j;
  }
  // A box at the top edge: its label cannot go above, so it is kept inside the image.
  const auto top = PlaceCandidateLabels({cv::Rect(10, 0, 60, 40)}, {cv::Size(90, 16)}, {320, 240});
  EXPECT_GE(top[0].y, 0);
}

}  // namespace
}  // namespace salsa::harness
