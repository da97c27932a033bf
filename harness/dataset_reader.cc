#include "harness/dataset_reader.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <limits>

#include "harness/dataset_format.h"
#include "harness/errors.h"
#include "harness/io/csv_reader.h"
#include "harness/io/image_header.h"
#include "harness/io/read_file.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::uintmax_t kMaxIndexBytes = 16ULL << 20;

[[noreturn]] void Fail(const fs::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what);
}

std::string ReadDatasetFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    Fail(file, "missing (a dataset written by `salsa record` has it)");
  std::optional<std::string> bytes = ReadFileBytes(file);
  if (!bytes) Fail(file, "cannot be read");
  return std::move(*bytes);
}

// A CSV file of the dataset, its header checked.
CsvTable ReadTable(const fs::path& file, const std::string& header, std::string* storage) {
  *storage = ReadDatasetFile(file);
  try {
    return CsvTable::Parse(*storage, header);
  } catch (const CsvFormatError& e) {
    Fail(file, e.what());
  }
}

// index.json's field at a dotted path ("moves.0.t_s": a number indexes a list).
const Json& Field(const Json& j, const fs::path& file, const std::string& dotted) {
  const Json* at = &j;
  for (std::size_t start = 0; start <= dotted.size();) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot - start);
    if (at->is_array() && !part.empty() &&
        part.find_first_not_of("0123456789") == std::string::npos && part.size() < 10 &&
        std::stoul(part) < at->size()) {
      at = &(*at)[std::stoul(part)];
    } else {
      if (!at->is_object() || !at->contains(part)) Fail(file, dotted + " is missing");
      at = &(*at)[part];
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *at;
}

std::int64_t IntField(const Json& j, const fs::path& file, const std::string& key, std::int64_t min,
                      std::int64_t max) {
  const Json& v = Field(j, file, key);
  if (!v.is_number_integer()) Fail(file, key + " is not an integer");
  const std::int64_t n = v.get<std::int64_t>();
  if (n < min || n > max) Fail(file, fmt::format("{} = {} is outside [{}, {}]", key, n, min, max));
  return n;
}

double DoubleField(const Json& j, const fs::path& file, const std::string& key) {
  const Json& v = Field(j, file, key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    Fail(file, key + " is not a finite number");
  return v.get<double>();
}

std::string StringField(const Json& j, const fs::path& file, const std::string& key) {
  const Json& v = Field(j, file, key);
  if (!v.is_string()) Fail(file, key + " is not a string");
  return v.get<std::string>();
}

FaultCounts FaultCountsFrom(const Json& j, const fs::path& file) {
  constexpr std::int64_t kMax = std::numeric_limits<int>::max();
  const auto n = [&](const char* key) {
    return static_cast<int>(IntField(j, file, std::string("faults.") + key, 0, kMax));
  };
  FaultCounts c;
  c.frames_dropped = n("frames_dropped");
  c.frames_frozen = n("frames_frozen");
  c.scans_dropped = n("scans_dropped");
  c.spurious_returns =
      IntField(j, file, "faults.spurious_returns", 0, std::numeric_limits<std::int64_t>::max());
  c.noisy_frames = n("noisy_frames");
  c.blurred_frames = n("blurred_frames");
  c.dimmed_frames = n("dimmed_frames");
  c.objects_moved = n("objects_moved");
  c.motion.kidnaps = n("kidnaps");
  c.motion.odometry_spikes = n("odometry_spikes");
  c.motion.slip_ticks = n("slip_ticks");
  return c;
}

// truth_grid.pgm as `salsa record` writes it (ROS map_server: P5, top row the
// highest y, 0 occupied, 254 free), into g.occupied.
void ReadTruthGridPgm(const fs::path& file, sim::TruthGrid* g) {
  const std::string bytes = ReadDatasetFile(file);
  const std::string header = fmt::format("P5\n{} {}\n255\n", g->width, g->height);
  const std::size_t cells = static_cast<std::size_t>(g->width) * g->height;
  if (bytes.compare(0, header.size(), header) != 0)
    Fail(file, fmt::format("not the {} x {} P5 grid index.json describes", g->width, g->height));
  if (bytes.size() != header.size() + cells)
    Fail(file, fmt::format("{} bytes of cells, expected {}", bytes.size() - header.size(), cells));
  g->occupied.assign(cells, 0);
  for (int r = 0; r < g->height; ++r) {
    const int iy = g->height - 1 - r;
    for (int ix = 0; ix < g->width; ++ix) {
      const auto v = static_cast<unsigned char>(bytes[header.size() + r * g->width + ix]);
      if (v != 0 && v != 254)
        Fail(file, fmt::format("cell ({}, {}) is {}: a truth grid holds 0 or 254 only", ix, iy, v));
      g->occupied[iy * g->width + ix] = v == 0 ? 1 : 0;
    }
  }
}

std::vector<Tick> ReadTicks(const DatasetIndex& idx) {
  const fs::path file = idx.dir / "ticks.csv";
  std::string text;
  const CsvTable t = ReadTable(file, kTicksHeader, &text);
  if (static_cast<std::int64_t>(t.rows()) != idx.ticks)
    Fail(file, fmt::format("{} ticks, index.json says {}", t.rows(), idx.ticks));
  std::vector<Tick> ticks(t.rows());
  int next_frame = 0;
  try {
    for (std::size_t r = 0; r < t.rows(); ++r) {
      Tick& k = ticks[r];
      k.index = t.Int(r, 0, static_cast<std::int64_t>(r), static_cast<std::int64_t>(r));
      k.t_s = t.Double(r, 1);
      k.distance_m = t.Double(r, 2);
      k.truth_pose = {t.Double(r, 3), t.Double(r, 4), t.Double(r, 5)};
      k.truth_increment = {t.Double(r, 6), t.Double(r, 7), t.Double(r, 8)};
      k.odometry = {t.Double(r, 9), t.Double(r, 10), t.Double(r, 11)};
      k.camera = t.Int(r, 12, 0, 1) == 1;
      k.laser = t.Int(r, 13, 0, 1) == 1;
      k.camera_frame =
          static_cast<int>(t.Int(r, 14, k.camera ? next_frame : -1, k.camera ? next_frame : -1));
      if (k.camera) ++next_frame;
      k.kidnapped = t.Int(r, 15, 0, 1) == 1;
    }
  } catch (const CsvFormatError& e) {
    Fail(file, e.what());
  }
  if (next_frame != idx.frames)
    Fail(file, fmt::format("{} camera ticks, index.json says {}", next_frame, idx.frames));
  return ticks;
}

void ReadFrames(const DatasetIndex& idx, DatasetStreams* s) {
  const fs::path file = idx.dir / "frames.csv";
  std::string text;
  const CsvTable t =
      ReadTable(file, "frame,tick,t_s,left,right,depth,object_ids,x_m,y_m,theta_rad", &text);
  try {
    int last = -1;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const int frame = static_cast<int>(t.Int(r, 0, last + 1, idx.frames - 1));
      const std::int64_t tick = t.Int(r, 1, 0, idx.ticks - 1);
      if (s->ticks[tick].camera_frame != frame)
        throw CsvFormatError(
            fmt::format("line {}: frame {} is not taken at tick {}", t.Line(r), frame, tick));
      const std::string id = fmt::format("{:06d}", frame);
      const char* dirs[] = {"left", "right", "depth", "object_ids"};
      for (int c = 0; c < 4; ++c) {
        if (t.Text(r, 3 + c) != fmt::format("{}/{}.png", dirs[c], id))
          throw CsvFormatError(fmt::format("line {}: {} is not {}/{}.png", t.Line(r),
                                           std::string(t.Text(r, 3 + c)), dirs[c], id));
      }
      s->frame_at_tick[tick] = frame;
      last = frame;
    }
  } catch (const CsvFormatError& e) {
    Fail(file, e.what());
  }
}

void ReadScans(const DatasetIndex& idx, DatasetStreams* s) {
  const fs::path file = idx.dir / "scans.csv";
  std::string header = "scan,tick,t_s";
  for (int i = 0; i < idx.beams; ++i) header += fmt::format(",r{}", i);
  std::string text;
  const CsvTable t = ReadTable(file, header, &text);
  if (static_cast<int>(t.rows()) != idx.scans)
    Fail(file, fmt::format("{} scans, index.json says {}", t.rows(), idx.scans));
  try {
    std::int64_t last_tick = -1;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      t.Int(r, 0, static_cast<std::int64_t>(r), static_cast<std::int64_t>(r));
      const std::int64_t tick = t.Int(r, 1, last_tick + 1, idx.ticks - 1);
      if (!s->ticks[tick].laser)
        throw CsvFormatError(fmt::format("line {}: tick {} takes no scan", t.Line(r), tick));
      std::vector<double> ranges(idx.beams);
      for (int b = 0; b < idx.beams; ++b) ranges[b] = t.Double(r, 3 + b);
      s->scan_at_tick[tick] = std::move(ranges);
      last_tick = tick;
    }
  } catch (const CsvFormatError& e) {
    Fail(file, e.what());
  }
}

void ReadObjects(const DatasetIndex& idx, DatasetStreams* s) {
  const fs::path file = idx.dir / "objects.csv";
  std::string text;
  const CsvTable t = ReadTable(file, "index,name,x_m,y_m,z_m", &text);
  try {
    for (std::size_t r = 0; r < t.rows(); ++r) {
      t.Int(r, 0, static_cast<std::int64_t>(r), static_cast<std::int64_t>(r));
      sim::FeatureObject f;
      f.body_name = std::string(t.Text(r, 1));
      if (f.body_name.rfind("feature_", 0) != 0 || f.body_name.size() == 8)
        throw CsvFormatError(fmt::format("line {}: '{}' is not a feature_ body", t.Line(r),
                                         f.body_name.substr(0, 40)));
      f.name = f.body_name.substr(8);
      f.position_world = {t.Double(r, 2), t.Double(r, 3), t.Double(r, 4)};
      s->objects.push_back(std::move(f));
    }
  } catch (const CsvFormatError& e) {
    Fail(file, e.what());
  }
  const int n = static_cast<int>(s->objects.size());
  const fs::path vfile = idx.dir / "visible.csv";
  const CsvTable v = ReadTable(vfile, kVisibleHeader, &text);
  try {
    for (std::size_t r = 0; r < v.rows(); ++r) {
      const int frame = static_cast<int>(v.Int(r, 0, 0, idx.frames - 1));
      sim::VisibleObject o;
      o.feature_index = static_cast<int>(v.Int(r, 1, 0, n - 1));
      const std::int64_t pixels = std::int64_t{idx.width_px} * idx.height_px;
      o.pixel_area = static_cast<int>(v.Int(r, 2, 1, pixels));
      o.bbox_px.x = static_cast<int>(v.Int(r, 3, 0, idx.width_px - 1));
      o.bbox_px.y = static_cast<int>(v.Int(r, 4, 0, idx.height_px - 1));
      o.bbox_px.width = static_cast<int>(v.Int(r, 5, 1, idx.width_px - o.bbox_px.x));
      o.bbox_px.height = static_cast<int>(v.Int(r, 6, 1, idx.height_px - o.bbox_px.y));
      o.in_image_fraction = v.Double(r, 7);
      o.depth_m = v.Double(r, 8);
      s->visible[frame].push_back(o);
    }
  } catch (const CsvFormatError& e) {
    Fail(vfile, e.what());
  }
  const fs::path mfile = idx.dir / "objects_moved.csv";
  const CsvTable m = ReadTable(mfile, kObjectsMovedHeader, &text);
  try {
    for (std::size_t r = 0; r < m.rows(); ++r) {
      const std::int64_t tick = m.Int(r, 0, 0, idx.ticks - 1);
      const int object = static_cast<int>(m.Int(r, 1, 0, n - 1));
      s->moved[tick].emplace_back(object,
                                  Eigen::Vector3d(m.Double(r, 2), m.Double(r, 3), m.Double(r, 4)));
    }
  } catch (const CsvFormatError& e) {
    Fail(mfile, e.what());
  }
}

// A PNG of the dataset, decoded only when its header claims the camera's size.
cv::Mat ReadPng(const fs::path& file, int width, int height, int type) {
  const std::string bytes = ReadDatasetFile(file);
  const std::vector<uchar> data(bytes.begin(), bytes.end());
  const auto size = ImageSizeFromHeader(data);
  if (!size || size->width != width || size->height != height)
    Fail(file, fmt::format("not a {} x {} PNG (the recording's camera)", width, height));
  cv::Mat img = cv::imdecode(data, cv::IMREAD_UNCHANGED);
  if (img.empty() || img.cols != width || img.rows != height || img.type() != type)
    Fail(file,
         type == CV_8UC3 ? "not a decodable 8-bit colour PNG" : "not a decodable 16-bit grey PNG");
  return img;
}

}  // namespace

DatasetIndex ReadDatasetIndex(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) Fail(dir, "no such dataset folder (written by `salsa record`)");
  const fs::path file = dir / "index.json";
  if (!fs::is_regular_file(file, ec))
    Fail(file, "missing: the folder is not a complete `salsa record` dataset");
  if (fs::file_size(file, ec) > kMaxIndexBytes) Fail(file, "larger than 16 MB: not an index");
  const std::string text = ReadDatasetFile(file);
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) Fail(file, "not a JSON object");
  DatasetIndex idx;
  idx.dir = dir;
  const std::string format = StringField(j, file, "format");
  if (format != kDatasetFormat)
    Fail(file, fmt::format("format '{}', this salsa replays '{}' (record the scenario again)",
                           format.substr(0, 40), kDatasetFormat));
  idx.scenario_name = StringField(j, file, "scenario");
  const Json& overrides = Field(j, file, "overrides");
  if (!overrides.is_array()) Fail(file, "overrides is not a list");
  for (const auto& o : overrides) {
    if (!o.is_string()) Fail(file, "overrides holds a non-string");
    try {
      idx.overrides.push_back(ParseOverride(o.get<std::string>()));
    } catch (const InputError& e) {
      Fail(file, std::string("overrides: ") + e.what());
    }
  }
  idx.ticks = IntField(j, file, "ticks", 1, kMaxTicks);
  idx.frames = static_cast<int>(IntField(j, file, "frames", 0, idx.ticks));
  idx.scans = static_cast<int>(IntField(j, file, "scans", 0, idx.ticks));
  idx.width_px = static_cast<int>(IntField(j, file, "camera.width_px", 1, 4096));
  idx.height_px = static_cast<int>(IntField(j, file, "camera.height_px", 1, 4096));
  idx.beams = static_cast<int>(IntField(j, file, "laser.beams", 1, 100'000));
  sim::TruthGrid& g = idx.truth_grid;
  g.cell_m = DoubleField(j, file, "truth_grid.cell_m");
  if (!(g.cell_m > 0)) Fail(file, "truth_grid.cell_m must be positive");
  g.origin_x_m = DoubleField(j, file, "truth_grid.origin_x_m");
  g.origin_y_m = DoubleField(j, file, "truth_grid.origin_y_m");
  g.width = static_cast<int>(IntField(j, file, "truth_grid.width", 1, 1'000'000));
  g.height = static_cast<int>(IntField(j, file, "truth_grid.height", 1, 1'000'000));
  if (std::int64_t{g.width} * g.height > kDatasetMaxGridCells)
    Fail(file, fmt::format("truth_grid is {} x {} cells, more than {}", g.width, g.height,
                           kDatasetMaxGridCells));
  g.min_x_m = DoubleField(j, file, "truth_grid.min_x_m");
  g.min_y_m = DoubleField(j, file, "truth_grid.min_y_m");
  g.max_x_m = DoubleField(j, file, "truth_grid.max_x_m");
  g.max_y_m = DoubleField(j, file, "truth_grid.max_y_m");
  idx.faults = FaultCountsFrom(j, file);
  const Json& moves = Field(j, file, "moves");
  if (!moves.is_array()) Fail(file, "moves is not a list");
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const std::string key = fmt::format("moves.{}.", i);
    ObjectMove m;
    m.body_name = StringField(j, file, key + "body_name");
    m.t_s = DoubleField(j, file, key + "t_s");
    m.first_camera_frame =
        static_cast<int>(IntField(j, file, key + "first_camera_frame", -1, idx.frames));
    idx.moves.push_back(std::move(m));
  }
  const Json& renderer = Field(j, file, "provenance.renderer");
  if (!renderer.is_object()) Fail(file, "provenance.renderer is not an object");
  idx.renderer = renderer;
  return idx;
}

Scenario LoadDatasetScenario(const DatasetIndex& idx, const std::vector<Override>& overrides) {
  std::vector<Override> all = idx.overrides;
  all.insert(all.end(), overrides.begin(), overrides.end());
  Scenario sc = LoadScenario(idx.dir / "scenario.yaml", all);
  sc.name = idx.scenario_name;
  return sc;
}

DatasetStreams ReadDatasetStreams(const DatasetIndex& idx, const Scenario& sc) {
  const fs::path index = idx.dir / "index.json";
  if (sc.camera.width_px != idx.width_px || sc.camera.height_px != idx.height_px)
    Fail(index, fmt::format("camera {} x {}, its scenario.yaml says {} x {}", idx.width_px,
                            idx.height_px, sc.camera.width_px, sc.camera.height_px));
  if (sc.laser.beams != idx.beams)
    Fail(index,
         fmt::format("laser.beams {}, its scenario.yaml says {}", idx.beams, sc.laser.beams));
  if (idx.truth_grid.cell_m != sc.grid.cell_m)
    Fail(index, fmt::format("truth_grid.cell_m {}, its scenario.yaml says {}",
                            idx.truth_grid.cell_m, sc.grid.cell_m));
  DatasetStreams s;
  s.ticks = ReadTicks(idx);
  ReadFrames(idx, &s);
  ReadScans(idx, &s);
  ReadObjects(idx, &s);
  s.truth_grid = idx.truth_grid;
  ReadTruthGridPgm(idx.dir / "truth_grid.pgm", &s.truth_grid);
  return s;
}

sim::StereoFrame ReadDatasetFrame(const DatasetIndex& idx, const DatasetStreams& s, int frame,
                                  const Tick& tick) {
  const std::string id = fmt::format("{:06d}.png", frame);
  sim::StereoFrame f;
  f.left_bgr = ReadPng(idx.dir / "left" / id, idx.width_px, idx.height_px, CV_8UC3);
  f.right_bgr = ReadPng(idx.dir / "right" / id, idx.width_px, idx.height_px, CV_8UC3);
  const cv::Mat ids = ReadPng(idx.dir / "object_ids" / id, idx.width_px, idx.height_px, CV_16UC1);
  ids.convertTo(f.object_ids, CV_32S, 1.0, -16.0);
  // Ids index objects.csv (or are sim::kNone .. sim::kFloor): nothing else may reach the scoring.
  double lo = 0, hi = 0;
  cv::minMaxLoc(f.object_ids, &lo, &hi);
  if (lo < sim::kFloor || hi >= static_cast<double>(s.objects.size()))
    Fail(idx.dir / "object_ids" / id,
         fmt::format("holds object id {} (stored {}): objects.csv lists {} objects",
                     static_cast<int>(lo < sim::kFloor ? lo : hi),
                     static_cast<int>(lo < sim::kFloor ? lo : hi) + 16, s.objects.size()));
  if (const auto it = s.visible.find(frame); it != s.visible.end()) f.visible = it->second;
  f.robot_pose = tick.truth_pose;
  return f;
}

}  // namespace salsa::harness
