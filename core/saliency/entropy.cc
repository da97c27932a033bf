#include "core/saliency/entropy.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/saliency/level_regions.h"

namespace salsa::saliency {
namespace {

template <typename T>
void QuantiseRows(const cv::Mat& channel, int bins, int levels, const cv::Mat& valid,
                  cv::Mat& out) {
  std::vector<uchar> lut(static_cast<size_t>(bins));
  for (int g = 0; g < bins; ++g) lut[g] = static_cast<uchar>(g * levels / bins);
  for (int r = 0; r < channel.rows; ++r) {
    const T* g = channel.ptr<T>(r);
    const uchar* m = valid.empty() ? nullptr : valid.ptr<uchar>(r);
    uchar* o = out.ptr<uchar>(r);
    for (int c = 0; c < channel.cols; ++c) {
      o[c] = (m == nullptr || m[c]) ? lut[g[c]] : kExcludedLevel;
    }
  }
}

void DivideByMax(cv::Mat& m) {
  double mx = 0.0;
  cv::minMaxLoc(m, nullptr, &mx);
  if (mx > 0.0) m *= 1.0 / mx;
}

}  // namespace

cv::Mat QuantiseLevels(const cv::Mat& channel, int bins, int levels, const cv::Mat& valid) {
  assert(levels >= 1 && levels < kExcludedLevel);
  cv::Mat out(channel.size(), CV_8U);
  if (channel.depth() == CV_8U) {
    QuantiseRows<uchar>(channel, bins, levels, valid, out);
  } else {
    assert(channel.depth() == CV_16U);
    QuantiseRows<uint16_t>(channel, bins, levels, valid, out);
  }
  return out;
}

std::vector<double> CentreEntropies(const std::vector<cv::Point2d>& centres, double sigma_px,
                                    EntropyMode mode) {
  assert(sigma_px > 0.0);
  std::vector<double> entropy(centres.size(), 0.0);
  if (centres.empty()) return entropy;
  const double radius = 3.0 * sigma_px;
  const double radius2 = radius * radius;
  const double inv_2s2 = 1.0 / (2.0 * sigma_px * sigma_px);

  // Uniform grid with cells of side `radius`: neighbours lie in the 3×3 cells around.
  double min_x = centres[0].x, min_y = centres[0].y, max_x = min_x, max_y = min_y;
  for (const auto& p : centres) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  // Cells no smaller than the radius keep every neighbour in the 3x3 block; a
  // radius far below the image's extent would ask for billions of cells, so
  // the grid is capped at 2048 x 2048 (cells then larger than the radius).
  const double side = std::max(radius, std::max(max_x - min_x, max_y - min_y) / 2048.0);
  const int nx = static_cast<int>((max_x - min_x) / side) + 1;
  const int ny = static_cast<int>((max_y - min_y) / side) + 1;
  auto cell_of = [&](const cv::Point2d& p, int& cx, int& cy) {
    cx = std::min(nx - 1, static_cast<int>((p.x - min_x) / side));
    cy = std::min(ny - 1, static_cast<int>((p.y - min_y) / side));
  };
  // Counting sort of the centres by cell.
  std::vector<int> start(static_cast<size_t>(nx) * ny + 1, 0);
  std::vector<int> cell(centres.size());
  for (size_t i = 0; i < centres.size(); ++i) {
    int cx, cy;
    cell_of(centres[i], cx, cy);
    cell[i] = cy * nx + cx;
    ++start[cell[i] + 1];
  }
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<int> order(centres.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < centres.size(); ++i) order[fill[cell[i]]++] = static_cast<int>(i);
  }

  for (size_t i = 0; i < centres.size(); ++i) {
    const cv::Point2d& pi = centres[i];
    const int cx = cell[i] % nx, cy = cell[i] / nx;
    double sum_p = 0.0, sum_plogp = 0.0;  // Σ p_j and −Σ p_j ln p_j over j ≠ i
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
        const int k = y * nx + x;
        for (int t = start[k]; t < start[k + 1]; ++t) {
          const int j = order[t];
          if (j == static_cast<int>(i)) continue;
          const double dx = centres[j].x - pi.x, dy = centres[j].y - pi.y;
          const double d2 = dx * dx + dy * dy;
          if (d2 > radius2) continue;
          const double e = d2 * inv_2s2;  // −ln p_j
          const double p = std::exp(-e);
          sum_p += p;
          sum_plogp += p * e;
        }
      }
    }
    if (mode == EntropyMode::kWeighted) {
      entropy[i] = sum_plogp;
    } else {
      const double z = 1.0 + sum_p;  // the centre itself has p = 1, −1·ln 1 = 0
      entropy[i] = std::log(z) + sum_plogp / z;
    }
  }
  return entropy;
}

namespace {

// E_i / max E per region (0 for regions below min_region_px): a channel map is
// these values painted on their regions, so the normalisation can be done here.
// With scale_large, a region larger than the neighbourhood disc π(3σ_e)² gets
// E_i × disc area / region area.
std::vector<float> NormalisedRegionEntropy(const LevelRegions& regions, int min_region_px,
                                           double sigma_px, EntropyMode mode, bool scale_large) {
  std::vector<cv::Point2d> centres;
  std::vector<int> centre_of_region(regions.area_px.size(), -1);
  for (size_t k = 0; k < regions.area_px.size(); ++k) {
    if (regions.area_px[k] >= min_region_px) {
      centre_of_region[k] = static_cast<int>(centres.size());
      centres.push_back(regions.centroid[k]);
    }
  }
  std::vector<double> e = CentreEntropies(centres, sigma_px, mode);
  if (scale_large) {
    const double disc_px = CV_PI * 9.0 * sigma_px * sigma_px;
    for (size_t k = 0; k < regions.area_px.size(); ++k) {
      const int i = centre_of_region[k];
      if (i >= 0 && regions.area_px[k] > disc_px) e[i] *= disc_px / regions.area_px[k];
    }
  }
  const double mx = e.empty() ? 0.0 : *std::max_element(e.begin(), e.end());
  std::vector<float> value(regions.area_px.size(), 0.0f);
  if (mx <= 0.0) return value;
  for (size_t k = 0; k < value.size(); ++k) {
    if (centre_of_region[k] >= 0) value[k] = static_cast<float>(e[centre_of_region[k]] / mx);
  }
  return value;
}

std::vector<uchar> LevelTable(int bins, int levels) {
  std::vector<uchar> lut(static_cast<size_t>(bins));
  for (int g = 0; g < bins; ++g) lut[g] = static_cast<uchar>(g * levels / bins);
  return lut;
}

}  // namespace

cv::Mat EntropyMap(const cv::Mat& levels, int min_region_px, double sigma_px, EntropyMode mode,
                   bool scale_large_regions) {
  const LevelRegions regions = LabelLevelRegions(levels);
  return PaintRegions(
      regions, NormalisedRegionEntropy(regions, min_region_px, sigma_px, mode, scale_large_regions),
      levels.size());
}

EntropyMaps ComputeEntropy(const HsvImage& hsv, const DetectorOptions& options, bool channel_maps) {
  const double sigma_px = options.sigma_entropy_frac * hsv.sat.cols;
  std::array<LevelRegions, 3> regions;
  std::array<std::vector<float>, 3> value;
  auto one = [&](int c) {
    if (c == 0) {
      regions[c] = LabelLevelRegions(hsv.hue_deg, LevelTable(kHueBins, options.entropy_levels),
                                     hsv.hue_defined);
    } else {
      regions[c] = LabelLevelRegions(c == 1 ? hsv.sat : hsv.val,
                                     LevelTable(kByteBins, options.entropy_levels), cv::Mat());
    }
    value[c] = NormalisedRegionEntropy(regions[c], options.min_region_px, sigma_px,
                                       options.entropy_mode, options.scale_large_region_entropy);
  };
  if (options.parallel) {
    cv::parallel_for_(cv::Range(0, 3), [&](const cv::Range& r) {
      for (int c = r.start; c < r.end; ++c) one(c);
    });
  } else {
    for (int c = 0; c < 3; ++c) one(c);
  }
  // E_H + E_S + E_V painted run by run into one map (no per-channel map unless asked).
  EntropyMaps maps;
  maps.combined = cv::Mat::zeros(hsv.sat.size(), CV_32F);
  for (int c = 0; c < 3; ++c) {
    for (const LevelRun& run : regions[c].runs) {
      const float v = value[c][run.region];
      if (v == 0.0f) continue;
      float* row = maps.combined.ptr<float>(run.row);
      for (int x = run.begin; x < run.end; ++x) row[x] += v;
    }
    if (channel_maps) maps.channel[c] = PaintRegions(regions[c], value[c], hsv.sat.size());
  }
  DivideByMax(maps.combined);
  return maps;
}

}  // namespace salsa::saliency
