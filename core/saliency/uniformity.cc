#include "core/saliency/uniformity.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace salsa::saliency {
namespace {

template <typename T>
void Count(const cv::Mat& channel, const cv::Mat& mask, std::vector<double>& counts) {
  for (int r = 0; r < channel.rows; ++r) {
    const T* g = channel.ptr<T>(r);
    const uchar* m = mask.ptr<uchar>(r);
    for (int c = 0; c < channel.cols; ++c) {
      if (m[c]) counts[g[c]] += 1.0;
    }
  }
}

template <typename T>
void ApplyRows(const cv::Mat& channel, const std::vector<float>& lut, const cv::Mat& valid,
               cv::Mat& out) {
  for (int r = 0; r < channel.rows; ++r) {
    const T* g = channel.ptr<T>(r);
    const uchar* m = valid.empty() ? nullptr : valid.ptr<uchar>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < channel.cols; ++c) o[c] = (m == nullptr || m[c]) ? lut[g[c]] : 0.0f;
  }
}

float MaxOf(const std::vector<float>& v) {
  return v.empty() ? 0.0f : *std::max_element(v.begin(), v.end());
}

}  // namespace

std::vector<double> HistogramWeights(const cv::Mat& channel, const cv::Mat& mask, int bins) {
  assert(channel.size() == mask.size() && mask.type() == CV_8U);
  std::vector<double> counts(static_cast<size_t>(bins), 0.0);
  if (channel.depth() == CV_8U) {
    assert(bins >= 256);
    Count<uchar>(channel, mask, counts);
  } else {
    assert(channel.depth() == CV_16U);
    Count<uint16_t>(channel, mask, counts);  // values asserted < bins by the caller's contract
  }
  double total = 0.0;
  for (double n : counts) total += n;
  if (total > 0.0) {
    for (double& n : counts) n /= total;
  }
  return counts;
}

std::vector<float> UniformityLut(const std::vector<double>& weights, double sigma, bool circular) {
  const int bins = static_cast<int>(weights.size());
  // Kernel by integer distance: at most bins (linear) or bins/2 (circular).
  std::vector<double> kernel(static_cast<size_t>(bins), 0.0);
  for (int d = 0; d < bins; ++d) kernel[d] = std::exp(-(double(d) * d) / (2.0 * sigma * sigma));
  std::vector<double> lut(static_cast<size_t>(bins), 0.0);
  for (int i = 0; i < bins; ++i) {
    const double w = weights[i];
    if (w == 0.0) continue;
    for (int g = 0; g < bins; ++g) {
      int d = std::abs(g - i);
      if (circular) d = std::min(d, bins - d);
      lut[g] += w * kernel[d];
    }
  }
  return std::vector<float>(lut.begin(), lut.end());
}

void NormaliseByMax(std::vector<float>& lut) {
  const float mx = MaxOf(lut);
  if (mx <= 0.0f) return;
  for (float& v : lut) v /= mx;
}

cv::Mat ApplyLut(const cv::Mat& channel, const std::vector<float>& lut, const cv::Mat& valid) {
  cv::Mat out(channel.size(), CV_32F);
  if (channel.depth() == CV_8U) {
    ApplyRows<uchar>(channel, lut, valid, out);
  } else {
    ApplyRows<uint16_t>(channel, lut, valid, out);
  }
  return out;
}

UniformityMaps ComputeUniformity(const HsvImage& hsv, const cv::Mat& feature_mask,
                                 const DetectorOptions& options, bool channel_maps) {
  assert(feature_mask.size() == hsv.sat.size() && feature_mask.type() == CV_8U);
  // All six histograms in one pass: counts[set][channel][value], set 0 = feature, 1 = background.
  std::array<std::array<std::vector<int>, 3>, 2> counts;
  for (auto& set : counts) {
    set[kHue].assign(kHueBins, 0);
    set[kSat].assign(kByteBins, 0);
    set[kVal].assign(kByteBins, 0);
  }
  for (int r = 0; r < hsv.sat.rows; ++r) {
    const uint16_t* h = hsv.hue_deg.ptr<uint16_t>(r);
    const uchar* s = hsv.sat.ptr<uchar>(r);
    const uchar* v = hsv.val.ptr<uchar>(r);
    const uchar* d = hsv.hue_defined.ptr<uchar>(r);
    const uchar* m = feature_mask.ptr<uchar>(r);
    for (int c = 0; c < hsv.sat.cols; ++c) {
      auto& set = counts[m[c] ? 0 : 1];
      ++set[kSat][s[c]];
      ++set[kVal][v[c]];
      set[kHue][h[c]] += d[c] ? 1 : 0;
    }
  }
  const std::array<double, 3> sigma = {options.sigma_hue_deg, options.sigma_sat, options.sigma_val};
  std::array<std::vector<float>, 3> lut_f, lut_b;
  auto weights = [](const std::vector<int>& n) {
    double total = 0.0;
    for (int k : n) total += k;
    std::vector<double> w(n.size(), 0.0);
    if (total > 0.0) {
      for (size_t i = 0; i < n.size(); ++i) w[i] = n[i] / total;
    }
    return w;
  };
  for (int c = 0; c < 3; ++c) {
    lut_f[c] = UniformityLut(weights(counts[0][c]), sigma[c], c == kHue);
    lut_b[c] = UniformityLut(weights(counts[1][c]), sigma[c], c == kHue);
    NormaliseByMax(lut_f[c]);
    NormaliseByMax(lut_b[c]);
  }

  // Difference LUTs: one read per channel and pixel.
  std::array<std::vector<float>, 3> diff;
  for (int c = 0; c < 3; ++c) {
    diff[c].resize(lut_f[c].size());
    for (size_t g = 0; g < diff[c].size(); ++g) diff[c][g] = lut_f[c][g] - lut_b[c][g];
  }

  UniformityMaps maps;
  maps.combined.create(hsv.sat.size(), CV_32F);
  auto rows = [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const uint16_t* h = hsv.hue_deg.ptr<uint16_t>(r);
      const uchar* s = hsv.sat.ptr<uchar>(r);
      const uchar* v = hsv.val.ptr<uchar>(r);
      const uchar* d = hsv.hue_defined.ptr<uchar>(r);
      float* o = maps.combined.ptr<float>(r);
      for (int c = 0; c < hsv.sat.cols; ++c) {
        const float u = (d[c] ? diff[kHue][h[c]] : 0.0f) + diff[kSat][s[c]] + diff[kVal][v[c]];
        o[c] = u > 0.0f ? u : 0.0f;
      }
    }
  };
  if (options.parallel) {
    cv::parallel_for_(cv::Range(0, hsv.sat.rows), rows);
  } else {
    rows(cv::Range(0, hsv.sat.rows));
  }
  double mx = 0.0;
  cv::minMaxLoc(maps.combined, nullptr, &mx);
  if (mx > 0.0) maps.combined *= 1.0 / mx;

  if (channel_maps) {
    for (int c = 0; c < 3; ++c) {
      const cv::Mat& channel = c == kHue ? hsv.hue_deg : (c == kSat ? hsv.sat : hsv.val);
      const cv::Mat valid = c == kHue ? hsv.hue_defined : cv::Mat();
      maps.feature[c] = ApplyLut(channel, lut_f[c], valid);
      maps.background[c] = ApplyLut(channel, lut_b[c], valid);
    }
  }
  return maps;
}

}  // namespace salsa::saliency
