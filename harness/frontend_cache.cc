#include "harness/frontend_cache.h"

#include <fmt/format.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <memory>
#include <sstream>
#include <string_view>

#include "harness/errors.h"
#include "harness/io/atomic_file.h"
#include "harness/io/binary_io.h"
#include "harness/io/read_file.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

std::string LeftName(int frame) {
  return fmt::format("left/{:06d}.jpg", frame);
}

void MakeDirs(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec)
    throw EnvironmentError(p.string() +
                           ": cannot create the front-end cache folder: " + ec.message());
}

}  // namespace

pipeline::FrameMeasurement ForCache(const pipeline::FrameMeasurement& m) {
  pipeline::FrameMeasurement c;
  c.repeated = m.repeated;
  c.stereo_ms = m.stereo_ms;
  c.observations = m.observations;
  c.detection.num_keypoints = m.detection.num_keypoints;
  c.detection.num_candidates = m.detection.num_candidates;
  c.detection.num_selected = m.detection.num_selected;
  c.detection.timings = m.detection.timings;
  for (const auto& f : m.detection.features) {
    saliency::SalientFeature s;
    s.bbox = f.bbox;
    s.keypoints = f.keypoints;
    s.descriptors = f.descriptors;
    s.s_in = f.s_in, s.s_out = f.s_out, s.ratio = f.ratio;
    s.candidate_index = f.candidate_index;
    c.detection.features.push_back(std::move(s));
  }
  return c;
}

FrontEndCache::FrontEndCache(fs::path dir, FrontEndKey key)
    : dir_(std::move(dir)), entry_(dir_ / key.hash), key_(std::move(key)) {
  MakeDirs(dir_);
}

FrontEndCache::~FrontEndCache() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

bool FrontEndCache::Load(int expected_frames, std::size_t expected_scans, std::string* problem) {
  problem->clear();
  std::error_code ec;
  if (!fs::exists(entry_ / "frames.bin", ec)) {
    if (fs::exists(entry_, ec)) {
      *problem = "it has no frames.bin";
      fs::remove_all(entry_, ec);
    }
    return false;
  }
  try {
    const std::optional<std::string> file = ReadFileBytes(entry_ / "frames.bin");
    if (!file) throw BinaryFormatError("frames.bin cannot be read");
    const std::string_view bytes(*file);
    FrontEndData data = [&] {
      try {
        return ParseFrontEndFrames(bytes, key_.text);
      } catch (const BinaryFormatError& e) {
        throw BinaryFormatError(std::string("frames.bin: ") + e.what());
      }
    }();
    if (static_cast<int>(data.frames.size()) != expected_frames)
      throw BinaryFormatError(
          fmt::format("holds {} frames, the run takes {}", data.frames.size(), expected_frames));
    if (data.scans.size() != expected_scans)
      throw BinaryFormatError(
          fmt::format("holds {} scans, the run takes {}", data.scans.size(), expected_scans));
    std::optional<std::string> renderer = ReadFileBytes(entry_ / "renderer.json");
    if (renderer) renderer_json_ = std::move(*renderer);
    if (!renderer || !nlohmann::json::accept(renderer_json_))
      throw BinaryFormatError("renderer.json is missing or not JSON");
    for (auto& s : data.scans) {
      const std::int64_t tick = s.tick;
      if (!loaded_scans_.emplace(tick, std::move(s)).second)
        throw BinaryFormatError(fmt::format("two scans at tick {}", tick));
    }
    for (auto& f : data.frames) {
      if (f.camera_frame >= expected_frames || loaded_.count(f.camera_frame))
        throw BinaryFormatError(fmt::format("frame {} is out of order", f.camera_frame));
      if (!fs::is_regular_file(entry_ / LeftName(f.camera_frame), ec))
        throw BinaryFormatError(LeftName(f.camera_frame) + " is missing");
      const int index = f.camera_frame;
      loaded_.emplace(index, std::move(f));
    }
  } catch (const BinaryFormatError& e) {
    *problem = e.what();
    loaded_.clear();
    loaded_scans_.clear();
    fs::remove_all(entry_, ec);
    return false;
  }
  hit_ = true;
  return true;
}

const CachedFrame* FrontEndCache::Frame(int camera_frame) const {
  const auto it = loaded_.find(camera_frame);
  return it == loaded_.end() ? nullptr : &it->second;
}

const CachedScan* FrontEndCache::Scan(std::int64_t tick) const {
  const auto it = loaded_scans_.find(tick);
  return it == loaded_scans_.end() ? nullptr : &it->second;
}

cv::Mat FrontEndCache::LeftImage(int camera_frame) const {
  return cv::imread((entry_ / LeftName(camera_frame)).string(), cv::IMREAD_COLOR);
}

fs::path FrontEndCache::StagingPath() {
  if (staging_.empty()) {
    staging_ = dir_ / fmt::format(".{}.tmp-{}", key_.hash, getpid());
    std::error_code ec;
    fs::remove_all(staging_, ec);
    MakeDirs(staging_ / "left");
  }
  return staging_;
}

void FrontEndCache::Add(CachedFrame frame, const cv::Mat& left_bgr) {
  WriteImageAtomically(StagingPath() / LeftName(frame.camera_frame), left_bgr,
                       {cv::IMWRITE_JPEG_QUALITY, 90});
  building_.frames.push_back(std::move(frame));
}

void FrontEndCache::AddScan(std::int64_t tick, const std::vector<double>& truth_ranges_m,
                            const std::vector<int>& hit_geoms) {
  building_.scans.push_back({tick, truth_ranges_m, {hit_geoms.begin(), hit_geoms.end()}});
}

void FrontEndCache::Commit(const fs::path& panel_dir, const std::string& renderer_json) {
  const fs::path stage = StagingPath();
  std::error_code ec;
  if (!panel_dir.empty() && panel_dir != stage / "panels" && fs::is_directory(panel_dir, ec)) {
    fs::copy(panel_dir, stage / "panels", fs::copy_options::recursive, ec);
    if (ec) throw EnvironmentError(stage.string() + ": cannot copy the panels: " + ec.message());
  }
  WriteFileAtomically(stage / "key.txt", key_.text);
  WriteFileAtomically(stage / "renderer.json", renderer_json);
  WriteFileAtomically(stage / "frames.bin", SerializeFrontEndFrames(key_.text, building_));
  building_ = {};
  fs::rename(stage, entry_, ec);
  // A trial beside this one built the same entry first: keep that one.
  fs::remove_all(stage, ec);
  staging_.clear();
}

}  // namespace salsa::harness
