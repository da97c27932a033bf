// Generate(): draws until an apartment passes every check, then renders its textures.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "assets/recipe/textures.h"
#include "sim/apartment/apartment.h"
#include "sim/apartment/furnish.h"
#include "sim/apartment/image_pool.h"
#include "sim/apartment/plan.h"
#include "sim/apartment/procedural_images.h"
#include "sim/apartment/visibility.h"
#include "sim/errors.h"

namespace salsa::sim::apartment {
namespace {

constexpr int kMinWellSeen = 5;  // feature objects seen in at least kWellSeenFrames frames
constexpr int kWellSeenFrames = 10;
constexpr int kMinSeenFrames = 3;  // a feature seen less than this is removed

// One draw; nullopt (and *why) when it fails a check.
std::optional<Apartment> Draw(const GenerateOptions& o, std::uint64_t sub_seed, std::string* why) {
  Rng rng(sub_seed);
  Apartment a;
  a.options = o;
  a.sub_seed = sub_seed;
  const double W =
      o.width_m > 0 ? o.width_m : std::round(rng.Uniform(o.size_min_m, o.size_max_m) * 20) / 20;
  const double H =
      o.height_m > 0 ? o.height_m : std::round(rng.Uniform(o.size_min_m, o.size_max_m) * 20) / 20;
  Rng layout_rng = rng.Fork("layout");
  auto layout = DrawLayout(layout_rng, W, H, o.rooms, o.door_min_m, o.door_max_m);
  if (!layout) {
    *why = "the partition cannot hold the rooms with a cycle of doors";
    return std::nullopt;
  }
  a.layout = std::move(*layout);
  Rng furnish_rng = rng.Fork("furnish");
  if (!Furnish(furnish_rng, &a, why)) return std::nullopt;
  Rng path_rng = rng.Fork("path");
  if (!PlanLoop(path_rng, &a, why)) return std::nullopt;
  a.start.theta_rad = BestStartHeading(a);
  // Face the start heading again at the end, so the first features are seen once more.
  const ClearanceMap m(a);
  for (double nudge : {0.3, 0.15}) {
    const double nx = a.start.x_m + nudge * std::cos(a.start.theta_rad),
                 ny = a.start.y_m + nudge * std::sin(a.start.theta_rad);
    if (m.SegmentClear(a.start.x_m, a.start.y_m, nx, ny, kLineClearanceM)) {
      a.path.push_back({nx, ny});
      break;
    }
  }
  a.visibility = VisibilityAlongPath(&a);
  // Features (nearly) never seen are not part of this apartment.
  for (std::size_t i = a.objects.size(); i-- > 0;) {
    if (!a.objects[i].feature || a.visibility[i].frames >= kMinSeenFrames) continue;
    const std::string tex = a.objects[i].texture;
    std::erase_if(a.textures, [&](const Texture& t) { return t.name == tex && !tex.empty(); });
    std::erase_if(a.materials,
                  [&](const Material& mat) { return mat.name == "mat_" + a.objects[i].name; });
    a.objects.erase(a.objects.begin() + static_cast<long>(i));
    a.visibility.erase(a.visibility.begin() + static_cast<long>(i));
  }
  int well = 0, posters = 0;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    if (a.objects[i].feature && a.visibility[i].frames >= kWellSeenFrames) ++well;
    if (a.objects[i].kind == "poster") ++posters;
  }
  if (well < kMinWellSeen) {
    *why = std::to_string(well) + " feature objects seen in 10 frames or more, fewer than 5";
    return std::nullopt;
  }
  if (posters < o.posters_min) {
    *why = std::to_string(posters) + " posters visible from the path, fewer than posters_min";
    return std::nullopt;
  }
  if (o.aliasing) {
    int shared = 0;
    for (const Object& x : a.objects) {
      for (const Object& y : a.objects)
        shared += &x != &y && x.kind == "poster" && y.kind == "poster" && x.image == y.image;
    }
    if (shared == 0) {
      *why = "an aliased poster is not visible from the path";
      return std::nullopt;
    }
  }
  return a;
}

// Paste small photographs onto the fridge door as magnets.
void AddMagnets(const Object& fridge, const std::filesystem::path& root, cv::Mat3b* img) {
  int k = 0;
  for (int image : fridge.magnet_images) {
    const cv::Size s(44, 34);
    const cv::Mat3b photo = LoadPoolImage(ImagePool()[image], root, s);
    const int x = 24 + 70 * (k % 2), y = 300 + 60 * k;
    if (x + s.width + 4 > img->cols || y + s.height + 4 > img->rows) break;
    cv::rectangle(*img, cv::Rect(x - 3, y - 3, s.width + 6, s.height + 6),
                  cv::Scalar(250, 250, 250), cv::FILLED);
    photo.copyTo((*img)(cv::Rect(x, y, s.width, s.height)));
    ++k;
  }
}

void RenderTextures(Apartment* a) {
  const std::filesystem::path root = a->options.image_root;
  for (Texture& t : a->textures) {
    const std::string& s = t.source;
    if (s.rfind("recipe/", 0) == 0 && s != "recipe/fridge_front" && s != "recipe/floor_wood") {
      t.image = recipe::Texture(s.substr(7), t.size);
    } else if (s == "recipe/fridge_front" || s == "recipe/floor_wood") {
      t.image = recipe::Texture(s.substr(7), t.size);
      for (const Object& o : a->objects) {
        if (o.texture == t.name && o.kind == "fridge") AddMagnets(o, root, &t.image);
      }
    } else if (s.rfind("procedural/wallpaper_", 0) == 0) {
      t.image = DrawWallpaper(std::stoi(s.substr(21)), t.size);
    } else if (s.rfind("procedural/tiles_", 0) == 0) {
      t.image = DrawTiles(std::stoi(s.substr(17)), t.size);
    } else {
      const auto it = std::find_if(ImagePool().begin(), ImagePool().end(),
                                   [&](const PoolImage& p) { return p.id == s; });
      t.image = LoadPoolImage(*it, root, t.size);
    }
  }
}

}  // namespace

Apartment Generate(const GenerateOptions& options) {
  if (auto e = options.Validate()) throw InputError(*e);
  if (options.photo_share > 0) CheckImagePackages(options.image_root);
  std::vector<std::string> rejections;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    // Sub-seeds: the seed's own stream, one draw per attempt (recorded in generate.json).
    Rng seeder(options.seed * 0x100000001b3ull + 0x5a15a000ull);
    std::uint64_t sub = 0;
    for (int i = 0; i <= attempt; ++i) sub = seeder.Next();
    std::string why;
    std::optional<Apartment> a = Draw(options, sub, &why);
    if (!a) {
      rejections.push_back(why);
      continue;
    }
    a->attempt = attempt;
    a->rejections = rejections;
    RenderTextures(&*a);
    return std::move(*a);
  }
  // Why the draws failed, most frequent first.
  std::map<std::string, int> count;
  for (const std::string& r : rejections) ++count[r.substr(0, r.find(" ("))];
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [why, n] : count) ranked.push_back({-n, why});
  std::sort(ranked.begin(), ranked.end());
  std::string reasons;
  for (const auto& [n, why] : ranked)
    reasons += (reasons.empty() ? "" : "; ") + std::to_string(-n) + "x " + why;
  throw InputError("no valid apartment for seed " + std::to_string(options.seed) +
                   " in max_attempts = " + std::to_string(options.max_attempts) + " draws (" +
                   reasons + "); relax the options or raise max_attempts");
}

}  // namespace salsa::sim::apartment
