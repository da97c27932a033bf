#include "harness/io/stage_captions.h"

#include <cstdio>
#include <string>

namespace salsa::harness {
namespace {

const char* const kChannelName[3] = {"hue", "saturation", "value"};
const char* const kChannelLetter[3] = {"H", "S", "V"};

std::string Format(const char* fmt, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

ColourScale Unit01() {
  ColourScale s;
  s.ticks = {0.0, 0.25, 0.5, 0.75, 1.0};
  return s;
}

}  // namespace

StageCaption HsvCaption(int ch, const saliency::DetectorOptions& o) {
  StageCaption c;
  c.title =
      std::string("Fig. 3  ") + kChannelName[ch] + " " + kChannelLetter[ch] + " of the image (HSV)";
  if (ch == 0) {
    c.lines = {"grey level = hue angle, 0-360 deg (the band under the bar: the hue itself)",
               Format("black also where S < %.0f: hue undefined (min_saturation_for_hue)",
                      o.min_saturation_for_hue)};
    c.scale.lo = 0.0, c.scale.hi = 360.0, c.scale.unit = "deg";
    c.scale.ticks = {0.0, 60.0, 120.0, 180.0, 240.0, 300.0, 360.0};
    c.scale.hue_band = true;
    c.scale_caption = "hue";
  } else {
    c.lines = {ch == 1 ? "0 = grey (no colour), 255 = pure colour" : "0 = black, 255 = brightest"};
    c.scale.lo = 0.0, c.scale.hi = 255.0;
    c.scale.ticks = {0.0, 64.0, 128.0, 192.0, 255.0};
    c.scale_caption = kChannelName[ch];
  }
  return c;
}

StageCaption UniformityCaption(bool feature, int ch, const saliency::DetectorOptions& o) {
  static const char* const kFeatureFig[3] = {"Fig. 5", "Fig. 6a", "Fig. 6b"};
  static const char* const kBackgroundFig[3] = {"Fig. 8", "Fig. 9a", "Fig. 9b"};
  StageCaption c;
  c.title = std::string(feature ? kFeatureFig[ch] : kBackgroundFig[ch]) + "  uniformity of the " +
            (feature ? "feature" : "background") + " candidates, " + kChannelName[ch] + " (Eq. " +
            (feature ? "1" : "2") + ")";
  const double sigma = ch == 0 ? o.sigma_hue_deg : ch == 1 ? o.sigma_sat : o.sigma_val;
  c.lines = {
      std::string("how common the pixel's ") + kChannelName[ch] + " is among the " +
          (feature ? "feature-candidate pixels" : "background pixels (outside every candidate)"),
      Format(ch == 0
                 ? "histogram smoothed by sigma %.0f deg, divided by its maximum; hue undefined: 0"
                 : "histogram smoothed by sigma %.0f, divided by its maximum",
             sigma)};
  c.scale = Unit01();
  c.scale_caption = "uniformity";
  return c;
}

StageCaption CombinedUniformityCaption() {
  StageCaption c;
  c.title = "Fig. 10  combined uniformity (Eq. 3)";
  c.lines = {"sum over H, S, V of (feature uniformity - background uniformity), at least 0,",
             "divided by its maximum: bright = colours common on the candidates, rare around them"};
  c.scale = Unit01();
  c.scale_caption = "uniformity";
  return c;
}

StageCaption EntropyCaption(int ch, const saliency::DetectorOptions& o, int image_width) {
  StageCaption c;
  c.title = std::string("Fig. 12  entropy of the ") + kChannelName[ch] + " channel (Eq. 4)";
  c.lines = {
      Format("%.0f levels; each equal-level region of >= %.0f px gets E_i from its neighbours' "
             "distances",
             o.entropy_levels, o.min_region_px),
      Format("(sigma_e = %.1f px); divided by its maximum: bright = many varied regions nearby",
             o.sigma_entropy_frac * image_width)};
  c.scale = Unit01();
  c.scale_caption = "entropy";
  return c;
}

StageCaption CombinedEntropyCaption() {
  StageCaption c;
  c.title = "Fig. 13  combined entropy (Sec. 3.2)";
  c.lines = {"E_H + E_S + E_V, divided by its maximum"};
  c.scale = Unit01();
  c.scale_caption = "entropy";
  return c;
}

StageCaption SaliencyCaption() {
  StageCaption c;
  c.title = "Fig. 14  saliency = uniformity x entropy (Sec. 4.1)";
  c.lines = {"Fig. 10 times Fig. 13, pixel by pixel, divided by its maximum"};
  c.scale = Unit01();
  c.scale_caption = "saliency";
  return c;
}

}  // namespace salsa::harness
