#include "core/saliency/hsv.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace salsa::saliency {
namespace {

struct InverseTable {
  float v[256];
  InverseTable() {
    v[0] = 0.0f;
    for (int i = 1; i < 256; ++i) v[i] = 1.0f / static_cast<float>(i);
  }
  float operator[](int i) const { return v[i]; }
};
const InverseTable kInverse;

void ConvertRows(const cv::Mat& bgr, int min_sat, HsvImage& out, int row_begin, int row_end) {
  for (int r = row_begin; r < row_end; ++r) {
    const uchar* p = bgr.ptr<uchar>(r);
    uint16_t* h = out.hue_deg.ptr<uint16_t>(r);
    uchar* s = out.sat.ptr<uchar>(r);
    uchar* v = out.val.ptr<uchar>(r);
    uchar* def = out.hue_defined.ptr<uchar>(r);
    for (int c = 0; c < bgr.cols; ++c, p += 3) {
      const int b = p[0], g = p[1], rr = p[2];
      const int mx = std::max({b, g, rr});
      const int mn = std::min({b, g, rr});
      const int delta = mx - mn;
      v[c] = static_cast<uchar>(mx);
      const int sat = mx == 0 ? 0 : static_cast<int>(255.0f * delta * kInverse[mx] + 0.5f);
      s[c] = static_cast<uchar>(sat);
      int hue = 0;
      if (delta > 0) {
        // Sixty degrees per sextant; + 360 keeps the red sextant positive before rounding.
        const float k = 60.0f * kInverse[delta];
        float hd;
        if (mx == rr) {
          hd = (g - b) * k + 360.0f;
        } else if (mx == g) {
          hd = (b - rr) * k + 120.0f;
        } else {
          hd = (rr - g) * k + 240.0f;
        }
        hue = static_cast<int>(hd + 0.5f);
        if (hue >= 360) hue -= 360;
      }
      const bool defined = sat >= min_sat && delta > 0;
      h[c] = static_cast<uint16_t>(defined ? hue : 0);
      def[c] = defined ? 255 : 0;
    }
  }
}

}  // namespace

HsvImage ToHsv(const cv::Mat& bgr, int min_saturation_for_hue, bool parallel) {
  assert(!bgr.empty() && bgr.type() == CV_8UC3);
  HsvImage out;
  out.hue_deg.create(bgr.size(), CV_16U);
  out.sat.create(bgr.size(), CV_8U);
  out.val.create(bgr.size(), CV_8U);
  out.hue_defined.create(bgr.size(), CV_8U);
  if (parallel) {
    cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& r) {
      ConvertRows(bgr, min_saturation_for_hue, out, r.start, r.end);
    });
  } else {
    ConvertRows(bgr, min_saturation_for_hue, out, 0, bgr.rows);
  }
  return out;
}

}  // namespace salsa::saliency
