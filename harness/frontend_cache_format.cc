#include "harness/frontend_cache_format.h"

#include <cmath>
#include <cstring>

#include "harness/io/binary_io.h"

namespace salsa::harness {
namespace {

constexpr std::string_view kMagic = "SALSAFE\n";
constexpr std::size_t kMaxItems = 1'000'000;  // features, keypoints, rows per frame
constexpr int kDescriptorCols = 128;

// The file's checksum: FNV-1a's step over 8-byte words (then the tail's
// bytes), eight times fewer multiplications than Fnv1a64 on a 70 MB entry.
std::uint64_t Checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes.data() + i, 8);
    h = (h ^ word) * 0x100000001b3ull;
  }
  for (; i < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ull;
  return h;
}

void PutMat(ByteWriter& w, const cv::Mat& m) {  // CV_32F rows x 128 (or empty)
  w.Put<std::uint64_t>(m.empty() ? 0 : m.rows);
  for (int r = 0; r < (m.empty() ? 0 : m.rows); ++r)
    w.PutBytes(m.ptr<float>(r), sizeof(float) * kDescriptorCols);
}

cv::Mat GetMat(ByteReader& r, const char* what) {
  const std::size_t rows = r.Count(what, sizeof(float) * kDescriptorCols, kMaxItems);
  if (rows == 0) return {};
  cv::Mat m(static_cast<int>(rows), kDescriptorCols, CV_32F);
  r.GetBytes(m.data, rows * sizeof(float) * kDescriptorCols, what);
  return m;
}

// An observation's descriptor rows are rows of its feature's (the stereo
// matcher copies the matched left keypoints'): each is written as the index of
// the feature row it equals, or -1 and the row itself.
void PutRowsOf(ByteWriter& w, const cv::Mat& rows, const cv::Mat& source) {
  const int n = rows.empty() ? 0 : rows.rows;
  w.Put<std::uint64_t>(n);
  constexpr std::size_t kRowBytes = sizeof(float) * kDescriptorCols;
  for (int i = 0; i < n; ++i) {
    std::int32_t found = -1;
    for (int j = 0; j < (source.empty() ? 0 : source.rows) && found < 0; ++j)
      if (std::memcmp(rows.ptr<float>(i), source.ptr<float>(j), kRowBytes) == 0) found = j;
    w.Put<std::int32_t>(found);
    if (found < 0) w.PutBytes(rows.ptr<float>(i), kRowBytes);
  }
}

cv::Mat GetRowsOf(ByteReader& r, const cv::Mat& source) {
  const std::size_t n = r.Count("observation descriptors", 4, kMaxItems);
  if (n == 0) return {};
  cv::Mat m(static_cast<int>(n), kDescriptorCols, CV_32F);
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = r.Get<std::int32_t>("descriptor row");
    float* row = m.ptr<float>(static_cast<int>(i));
    if (index == -1) {
      r.GetBytes(row, sizeof(float) * kDescriptorCols, "descriptor row");
    } else if (index >= 0 && index < source.rows) {
      std::memcpy(row, source.ptr<float>(index), sizeof(float) * kDescriptorCols);
    } else {
      throw BinaryFormatError("an observation's descriptor row " + std::to_string(index) +
                              " is not one of its feature's " + std::to_string(source.rows));
    }
  }
  return m;
}

void PutKeypoints(ByteWriter& w, const std::vector<cv::KeyPoint>& kps) {
  w.Put<std::uint64_t>(kps.size());
  for (const auto& k : kps) {
    w.Put<float>(k.pt.x), w.Put<float>(k.pt.y), w.Put<float>(k.size), w.Put<float>(k.angle);
    w.Put<float>(k.response), w.Put<std::int32_t>(k.octave), w.Put<std::int32_t>(k.class_id);
  }
}

std::vector<cv::KeyPoint> GetKeypoints(ByteReader& r) {
  std::vector<cv::KeyPoint> kps(r.Count("keypoints", 28, kMaxItems));
  for (auto& k : kps) {
    k.pt.x = r.Get<float>("keypoint"), k.pt.y = r.Get<float>("keypoint");
    k.size = r.Get<float>("keypoint"), k.angle = r.Get<float>("keypoint");
    k.response = r.Get<float>("keypoint"), k.octave = r.Get<std::int32_t>("keypoint");
    k.class_id = r.Get<std::int32_t>("keypoint");
  }
  return kps;
}

void PutSums(ByteWriter& w, const DetectionMetrics& d) {
  for (int v : {d.frames, d.features, d.true_positive_features, d.objects_eligible,
                d.objects_detected, d.candidates, d.candidates_kept, d.candidates_rejected,
                d.rejected_true_features, d.kept_true_features})
    w.Put<std::int32_t>(v);
  w.Put<std::uint64_t>(d.per_object.size());
  for (const auto& [object, o] : d.per_object) {
    w.Put<std::int32_t>(object), w.Put<std::int32_t>(o.frames_eligible);
    w.Put<std::int32_t>(o.frames_detected);
  }
}

int NonNegative(ByteReader& r, const char* what) {
  const auto v = r.Get<std::int32_t>(what);
  if (v < 0) throw BinaryFormatError(std::string(what) + " is negative");
  return v;
}

DetectionMetrics GetSums(ByteReader& r) {
  DetectionMetrics d;
  for (int* v : {&d.frames, &d.features, &d.true_positive_features, &d.objects_eligible,
                 &d.objects_detected, &d.candidates, &d.candidates_kept, &d.candidates_rejected,
                 &d.rejected_true_features, &d.kept_true_features})
    *v = NonNegative(r, "detection sums");
  const std::size_t n = r.Count("per-object recall", 12, kMaxItems);
  for (std::size_t i = 0; i < n; ++i) {
    const int object = NonNegative(r, "object index");
    ObjectRecall& o = d.per_object[object];
    o.frames_eligible = NonNegative(r, "frames eligible");
    o.frames_detected = NonNegative(r, "frames detected");
  }
  return d;
}

double Finite(ByteReader& r, const char* what) {
  const double v = r.Get<double>(what);
  if (!std::isfinite(v)) throw BinaryFormatError(std::string(what) + " is not finite");
  return v;
}

void PutFrame(ByteWriter& w, const CachedFrame& f) {
  const auto& m = f.measured;
  w.Put<std::int32_t>(f.camera_frame);
  w.Put<std::uint8_t>(m.repeated ? 1 : 0);
  w.Put<double>(m.detection.timings.total_ms), w.Put<double>(m.stereo_ms);
  w.Put<std::int32_t>(m.detection.num_keypoints), w.Put<std::int32_t>(m.detection.num_candidates);
  w.Put<std::int32_t>(m.detection.num_selected);
  w.Put<std::uint64_t>(m.detection.features.size());
  for (const auto& s : m.detection.features) {
    for (int v : {s.bbox.x, s.bbox.y, s.bbox.width, s.bbox.height}) w.Put<std::int32_t>(v);
    w.Put<double>(s.s_in), w.Put<double>(s.s_out), w.Put<double>(s.ratio);
    w.Put<std::int32_t>(s.candidate_index);
    PutKeypoints(w, s.keypoints);
    PutMat(w, s.descriptors);
  }
  w.Put<std::uint64_t>(m.observations.size());
  for (std::size_t i = 0; i < m.observations.size(); ++i) {
    const auto& o = m.observations[i];
    w.Put<double>(o.range_m), w.Put<double>(o.bearing_rad);
    w.Put<std::int32_t>(o.feature_index);
    w.Put<double>(o.covariance(0, 0)), w.Put<double>(o.covariance(0, 1));
    w.Put<double>(o.covariance(1, 0)), w.Put<double>(o.covariance(1, 1));
    const auto& features = m.detection.features;
    const bool named = o.feature_index >= 0 && static_cast<std::size_t>(o.feature_index) <
                                                   features.size();  // else refused on read
    PutRowsOf(w, o.descriptors, named ? features[o.feature_index].descriptors : cv::Mat());
    w.Put<std::uint64_t>(o.row_points_robot_m.size());
    for (const auto& p : o.row_points_robot_m) w.Put<double>(p.x()), w.Put<double>(p.y());
    for (int k = 0; k < 3; ++k) w.Put<double>(o.point_camera_m[k]);
    w.Put<std::int32_t>(f.truth_index[i]);
  }
  PutSums(w, f.detection);
}

CachedFrame GetFrame(ByteReader& r) {
  CachedFrame f;
  auto& m = f.measured;
  f.camera_frame = NonNegative(r, "camera frame");
  m.repeated = r.Get<std::uint8_t>("repeated flag") != 0;
  m.detection.timings.total_ms = r.Get<double>("detect ms");
  m.stereo_ms = r.Get<double>("stereo ms");
  m.detection.num_keypoints = NonNegative(r, "keypoint count");
  m.detection.num_candidates = NonNegative(r, "candidate count");
  m.detection.num_selected = NonNegative(r, "selected count");
  m.detection.features.resize(r.Count("features", 60, kMaxItems));
  for (auto& s : m.detection.features) {
    s.bbox.x = NonNegative(r, "bbox"), s.bbox.y = NonNegative(r, "bbox");
    s.bbox.width = NonNegative(r, "bbox"), s.bbox.height = NonNegative(r, "bbox");
    s.s_in = r.Get<double>("s_in"), s.s_out = r.Get<double>("s_out");
    s.ratio = r.Get<double>("ratio");
    s.candidate_index = r.Get<std::int32_t>("candidate index");
    s.keypoints = GetKeypoints(r);
    s.descriptors = GetMat(r, "feature descriptors");
    if (static_cast<std::size_t>(s.descriptors.rows) != s.keypoints.size())
      throw BinaryFormatError("a feature's descriptors do not match its keypoints");
  }
  const std::size_t n_obs = r.Count("observations", 80, kMaxItems);
  m.observations.resize(n_obs);
  f.truth_index.resize(n_obs);
  for (std::size_t i = 0; i < n_obs; ++i) {
    auto& o = m.observations[i];
    o.range_m = Finite(r, "range"), o.bearing_rad = Finite(r, "bearing");
    o.feature_index = r.Get<std::int32_t>("feature index");
    if (o.feature_index < 0 ||
        static_cast<std::size_t>(o.feature_index) >= m.detection.features.size())
      throw BinaryFormatError("an observation names feature " + std::to_string(o.feature_index) +
                              " of " + std::to_string(m.detection.features.size()));
    o.covariance(0, 0) = Finite(r, "covariance"), o.covariance(0, 1) = Finite(r, "covariance");
    o.covariance(1, 0) = Finite(r, "covariance"), o.covariance(1, 1) = Finite(r, "covariance");
    o.descriptors = GetRowsOf(r, m.detection.features[o.feature_index].descriptors);
    o.row_points_robot_m.resize(r.Count("row points", 16, kMaxItems));
    for (auto& p : o.row_points_robot_m) p = {Finite(r, "row point"), Finite(r, "row point")};
    for (int k = 0; k < 3; ++k) o.point_camera_m[k] = Finite(r, "point");
    f.truth_index[i] = r.Get<std::int32_t>("truth index");
    if (f.truth_index[i] < -1) throw BinaryFormatError("a truth index is below -1");
  }
  f.detection = GetSums(r);
  return f;
}

}  // namespace

std::string SerializeFrontEndFrames(const std::string& key_text, const FrontEndData& data) {
  ByteWriter w;
  w.PutBytes(kMagic.data(), kMagic.size());
  w.Put<std::uint32_t>(kFrontEndCacheFormat);
  w.PutString(key_text);
  w.Put<std::uint64_t>(data.frames.size());
  for (const auto& f : data.frames) PutFrame(w, f);
  w.Put<std::uint64_t>(data.scans.size());
  for (const auto& s : data.scans) {
    w.Put<std::int64_t>(s.tick);
    w.Put<std::uint64_t>(s.truth_ranges_m.size());
    for (std::size_t i = 0; i < s.truth_ranges_m.size(); ++i) {
      w.Put<double>(s.truth_ranges_m[i]);
      w.Put<std::int32_t>(s.hit_geoms[i]);
    }
  }
  w.Put<std::uint64_t>(Checksum(w.bytes()));
  return std::move(w.bytes());
}

FrontEndData ParseFrontEndFrames(std::string_view bytes, const std::string& key_text,
                                 bool verify_checksum) {
  if (bytes.size() < kMagic.size() + 4 + 8 || bytes.substr(0, kMagic.size()) != kMagic)
    throw BinaryFormatError("not a salsa front-end cache file");
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  ByteReader tail(bytes.substr(bytes.size() - 8));
  if (verify_checksum && tail.Get<std::uint64_t>("checksum") != Checksum(body))
    throw BinaryFormatError("checksum mismatch (a truncated or corrupted file)");
  ByteReader r(body.substr(kMagic.size()));
  const auto version = r.Get<std::uint32_t>("format version");
  if (version != kFrontEndCacheFormat)
    throw BinaryFormatError("format version " + std::to_string(version) + ", this salsa reads " +
                            std::to_string(kFrontEndCacheFormat));
  if (r.GetString("key") != key_text) throw BinaryFormatError("written for another key");
  FrontEndData data;
  data.frames.resize(r.Count("frames", 60, kMaxItems));
  for (auto& f : data.frames) f = GetFrame(r);
  data.scans.resize(r.Count("scans", 16, kMaxItems * 10));
  for (auto& s : data.scans) {
    s.tick = r.Get<std::int64_t>("scan tick");
    if (s.tick < 0) throw BinaryFormatError("a scan's tick is negative");
    const std::size_t beams = r.Count("beams", 12, kMaxItems);
    s.truth_ranges_m.resize(beams);
    s.hit_geoms.resize(beams);
    for (std::size_t i = 0; i < beams; ++i) {
      s.truth_ranges_m[i] = r.Get<double>("range");
      s.hit_geoms[i] = r.Get<std::int32_t>("hit geom");
      const bool hit = s.hit_geoms[i] >= 0;
      if (s.hit_geoms[i] < -1 || hit != std::isfinite(s.truth_ranges_m[i]) ||
          (hit && s.truth_ranges_m[i] < 0))
        throw BinaryFormatError("a beam's range and hit disagree");
    }
  }
  if (r.left() != 0) throw BinaryFormatError("trailing bytes after the last scan");
  return data;
}

}  // namespace salsa::harness
