#include "core/saliency/level_regions.h"

#include "core/saliency/union_find.h"

#include <cassert>
#include <functional>

namespace salsa::saliency {
namespace {

// Level of pixel c of a row: Quantised reads channel values through a table.
struct Identity {
  const uchar* row;
  uchar operator()(int c) const { return row[c]; }
};

template <typename T>
struct Quantised {
  const T* row;
  const uchar* valid;  // may be null
  const uchar* level;
  uchar operator()(int c) const {
    return (valid != nullptr && !valid[c]) ? kExcludedLevel : level[row[c]];
  }
};

template <typename RowLevels>
LevelRegions Label(cv::Size size, const std::function<RowLevels(int)>& row_levels) {
  LevelRegions out;
  std::vector<LevelRun>& runs = out.runs;
  std::vector<uchar> run_level;
  runs.reserve(static_cast<size_t>(size.height) * 16);
  run_level.reserve(runs.capacity());
  // Provisional region per run = its index; parent is the union-find forest.
  std::vector<int> parent;
  parent.reserve(runs.capacity());
  size_t prev_begin = 0, prev_end = 0;  // runs of the previous row
  for (int r = 0; r < size.height; ++r) {
    const RowLevels lv = row_levels(r);
    const size_t row_begin = runs.size();
    for (int c = 0; c < size.width;) {
      const uchar v = lv(c);
      int e = c + 1;
      while (e < size.width && lv(e) == v) ++e;
      if (v != kExcludedLevel) {
        const int id = static_cast<int>(runs.size());
        runs.push_back({r, c, e, id});
        run_level.push_back(v);
        parent.push_back(id);
      }
      c = e;
    }
    // Merge with overlapping runs of the same level in the previous row (two pointers).
    size_t p = prev_begin;
    for (size_t k = row_begin; k < runs.size(); ++k) {
      while (p < prev_end && runs[p].end <= runs[k].begin) ++p;
      for (size_t q = p; q < prev_end && runs[q].begin < runs[k].end; ++q) {
        if (run_level[q] == run_level[k]) Union(parent, runs[q].region, runs[k].region);
      }
    }
    prev_begin = row_begin;
    prev_end = runs.size();
  }
  // Compact the roots to 0..n-1 (a root is its set's smallest index, so it comes first).
  std::vector<int> compact(parent.size(), -1);
  int n = 0;
  for (size_t i = 0; i < parent.size(); ++i) {
    const int root = Find(parent, static_cast<int>(i));
    if (compact[root] < 0) compact[root] = n++;
    compact[i] = compact[root];
  }
  out.area_px.assign(static_cast<size_t>(n), 0);
  std::vector<double> sx(static_cast<size_t>(n), 0.0), sy(static_cast<size_t>(n), 0.0);
  for (LevelRun& run : runs) {
    run.region = compact[run.region];
    const int len = run.end - run.begin;
    out.area_px[run.region] += len;
    sx[run.region] += 0.5 * static_cast<double>(run.begin + run.end - 1) * len;
    sy[run.region] += static_cast<double>(run.row) * len;
  }
  out.centroid.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out.centroid[i] = {sx[i] / out.area_px[i], sy[i] / out.area_px[i]};
  return out;
}

}  // namespace

LevelRegions LabelLevelRegions(const cv::Mat& levels) {
  assert(levels.type() == CV_8U);
  return Label<Identity>(levels.size(), [&](int r) { return Identity{levels.ptr<uchar>(r)}; });
}

LevelRegions LabelLevelRegions(const cv::Mat& channel, const std::vector<uchar>& level_of_value,
                               const cv::Mat& valid) {
  assert(valid.empty() || (valid.size() == channel.size() && valid.type() == CV_8U));
  auto valid_row = [&](int r) { return valid.empty() ? nullptr : valid.ptr<uchar>(r); };
  if (channel.depth() == CV_8U) {
    assert(level_of_value.size() >= 256);
    return Label<Quantised<uchar>>(channel.size(), [&](int r) {
      return Quantised<uchar>{channel.ptr<uchar>(r), valid_row(r), level_of_value.data()};
    });
  }
  assert(channel.depth() == CV_16U);
  return Label<Quantised<uint16_t>>(channel.size(), [&](int r) {
    return Quantised<uint16_t>{channel.ptr<uint16_t>(r), valid_row(r), level_of_value.data()};
  });
}

cv::Mat RegionLabelImage(const LevelRegions& regions, cv::Size size) {
  cv::Mat labels(size, CV_32S, cv::Scalar(-1));
  for (const LevelRun& run : regions.runs) {
    int* row = labels.ptr<int>(run.row);
    for (int c = run.begin; c < run.end; ++c) row[c] = run.region;
  }
  return labels;
}

cv::Mat PaintRegions(const LevelRegions& regions, const std::vector<float>& value, cv::Size size) {
  cv::Mat out = cv::Mat::zeros(size, CV_32F);
  for (const LevelRun& run : regions.runs) {
    float* row = out.ptr<float>(run.row);
    const float v = value[run.region];
    for (int c = run.begin; c < run.end; ++c) row[c] = v;
  }
  return out;
}

}  // namespace salsa::saliency
