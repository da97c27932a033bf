#include "harness/frontend_cache_key.h"

#include <fmt/format.h>

#include <opencv2/core/utility.hpp>

#include <regex>
#include <set>
#include <stdexcept>

#include "harness/build_id.h"
#include "harness/io/content_hash.h"
#include "harness/io/read_file.h"
#include "harness/scenario_sections.h"
#include "harness/version.h"
#include "harness/yaml_binder.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

std::string Num(double v) {
  return fmt::format("{:.17g}", v);
}

std::string ReadAll(const fs::path& file) {
  std::optional<std::string> bytes = ReadFileBytes(file);
  if (!bytes) throw std::runtime_error(file.string() + ": cannot read (front-end cache key)");
  return std::move(*bytes);
}

// The scene file's own bytes and then each referenced file's, depth first;
// a file seen before is named again but not re-read (no include cycles).
void HashInto(const fs::path& file, const fs::path& scene_dir, std::set<fs::path>* seen,
              std::string* out) {
  const fs::path canonical = fs::weakly_canonical(file);
  *out += "file " + file.filename().string() + "\n";
  if (!seen->insert(canonical).second) return;
  const std::string text = ReadAll(file);
  *out += ContentHash(text) + "\n";
  if (file.extension() != ".xml") return;
  static const std::regex kFileAttr(R"re(\bfile\s*=\s*"([^"]*)")re");
  static const std::regex kDirAttr(R"re(\b(texturedir|meshdir|assetdir)\s*=\s*"([^"]*)")re");
  std::vector<fs::path> dirs = {file.parent_path(), scene_dir};
  for (std::sregex_iterator it(text.begin(), text.end(), kDirAttr), end; it != end; ++it)
    dirs.push_back(scene_dir / (*it)[2].str());
  for (std::sregex_iterator it(text.begin(), text.end(), kFileAttr), end; it != end; ++it) {
    const fs::path ref = (*it)[1].str();
    std::error_code ec;
    bool found = false;
    for (const auto& d : dirs) {
      const fs::path candidate = ref.is_absolute() ? ref : d / ref;
      if (fs::is_regular_file(candidate, ec)) {
        HashInto(candidate, scene_dir, seen, out);
        found = true;
        break;
      }
    }
    if (!found) *out += "missing " + ref.string() + "\n";  // MuJoCo refuses such a scene
  }
}

void Section(const std::string& name, const std::function<void(YamlSection&)>& bind,
             const std::set<std::string>& skip, std::string* out) {
  YamlSection::FieldRecord record;
  YamlSection s(YAML::Node(YAML::NodeType::Undefined), name, "<front-end cache key>");
  s.RecordInto(&record);
  bind(s);
  for (const auto& [key, value] : record)
    if (!skip.count(key)) *out += key + "=" + value + "\n";
}

}  // namespace

std::string SceneFilesHash(const fs::path& scene_xml) {
  std::string listing;
  std::set<fs::path> seen;
  HashInto(scene_xml, scene_xml.parent_path(), &seen, &listing);
  return ContentHash(listing);
}

FrontEndKey FrontEndKeyFor(const Scenario& sc) {
  // A copy: the binders in record mode only read, but take non-const options.
  Scenario c = sc;
  std::string t = "format=salsa-frontend-cache-1\n";
  t += fmt::format("salsa_version={}\n", Version());
  t += fmt::format("salsa_build={}\n", ExecutableBuildId());
  t += fmt::format("opencv={}\n", cv::getVersionString());
  t += "scene=" + SceneFilesHash(sc.scene_path) + "\n";
  t += fmt::format("robot.start=({}, {}, {})\n", Num(sc.robot.start.x_m), Num(sc.robot.start.y_m),
                   Num(sc.robot.start.theta_rad));
  t += "path=";
  for (const auto& w : sc.path) t += fmt::format("[{}, {}]", Num(w.x_m), Num(w.y_m));
  t += "\n";
  Section(
      "camera", [&](YamlSection& s) { BindCamera(s, &c.camera); }, {}, &t);
  Section(
      "drive", [&](YamlSection& s) { BindDrive(s, &c.drive); }, {}, &t);
  // The entry keeps the exact scans; each run draws its own range noise on them.
  Section(
      "laser", [&](YamlSection& s) { BindLaser(s, &c.laser); }, {"laser.range_noise_m"}, &t);
  // `parallel` is threading only: the same features on one thread or many.
  Section(
      "detector", [&](YamlSection& s) { BindDetector(s, &c.detector); },
      {"detector.parallel", "detector.preset"}, &t);
  Section(
      "stereo", [&](YamlSection& s) { BindStereo(s, &c.stereo); }, {}, &t);
  // A kidnap carries the robot along its path: the poses the frames are taken at.
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    const Fault& f = sc.faults[i];
    if (f.type != FaultType::kKidnap) continue;
    t += fmt::format("faults[{}]=kidnap at {} carried {}\n", i, Num(f.from_s), Num(f.carried_s));
  }
  return {t, ContentHash(t)};
}

std::optional<std::string> FrontEndCacheUnsupported(const Scenario& sc) {
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    switch (sc.faults[i].type) {
      case FaultType::kCameraDropout:
      case FaultType::kFrozenFrames:
      case FaultType::kImageNoise:
      case FaultType::kImageBlur:
      case FaultType::kLightDim:
      case FaultType::kObjectMoved:
        return sc.faults[i].Describe(i) + " changes the images, which a cache entry does not hold";
      default:
        break;
    }
  }
  return std::nullopt;
}

}  // namespace salsa::harness
