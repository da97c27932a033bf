// `salsa generate` through the real binary: the folder it writes, byte
// identity, atomic replacement, bad options and a missing image package; and
// over 50 train-set seeds, the scene checked in MuJoCo: it loads with the
// robot, the path passes the path check both ways, the room graph is
// connected, every feature body is seen from its best view on the path, the
// truth grid agrees with the wall geometry and no two objects intersect.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <sstream>

#include "harness/io/content_hash.h"
#include "harness/scenario.h"
#include "harness/world_loader.h"
#include "sim/apartment/generate_options.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::TempDir;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json Json(const fs::path& p) {
  return nlohmann::json::parse(Read(p));
}

// Every file under dir, relative, sorted.
std::vector<std::string> Files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GenerateCli, WritesACompleteSelfContainedFolder) {
  TempDir t;
  const auto r = RunSalsa("generate --seed 1000 --out a 2>&1", t.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("test set"), std::string::npos) << r.out;
  for (const char* f : {"scene.xml", "loop.yaml", "loop_reverse.yaml", "generate.json"}) {
    EXPECT_TRUE(fs::is_regular_file(t / "a" / f)) << f;
  }
  const auto j = Json(t / "a/generate.json");
  EXPECT_EQ(j["seed"], 1000);
  EXPECT_EQ(j["set"], "test");
  EXPECT_FALSE(j["generator"]["version"].get<std::string>().empty());
  for (const auto& tex : j["textures"])
    EXPECT_TRUE(fs::is_regular_file(t / "a" / tex["file"].get<std::string>()));
  // Every texture the scene names is in the folder (nothing outside it).
  const std::string xml = Read(t / "a/scene.xml");
  for (std::size_t at = xml.find("file=\""); at != std::string::npos;
       at = xml.find("file=\"", at + 1)) {
    const std::string f = xml.substr(at + 6, xml.find('"', at + 6) - at - 6);
    EXPECT_EQ(f.rfind("assets/", 0), 0u) << f;
    EXPECT_TRUE(fs::is_regular_file(t / "a" / f)) << f;
  }
  // Each image's source file, package and licence; at least one photograph.
  int photos = 0;
  for (const auto& o : j["objects"]) {
    if (o["kind"] != "poster") continue;
    const auto& im = o["image"];
    EXPECT_FALSE(im["licence"].get<std::string>().empty());
    if (!im["package"].get<std::string>().empty()) {
      ++photos;
      EXPECT_TRUE(fs::is_regular_file(im["source_file"].get<std::string>()));
    }
  }
  EXPECT_GT(photos, 0);
  // Same thresholds as the shipped loop.
  const Scenario shipped =
      LoadScenario(fs::path(SALSA_SOURCE_DIR) / "scenes/three_rooms/loop.yaml");
  const Scenario gen = LoadScenario(t / "a/loop.yaml");
  ASSERT_EQ(gen.thresholds.size(), shipped.thresholds.size());
  for (std::size_t i = 0; i < gen.thresholds.size(); ++i) {
    EXPECT_EQ(gen.thresholds[i].metric, shipped.thresholds[i].metric);
    EXPECT_EQ(gen.thresholds[i].min, shipped.thresholds[i].min);
    EXPECT_EQ(gen.thresholds[i].max, shipped.thresholds[i].max);
  }
  // The scenario names the scene's content hash (scene.xml, then each texture in generate.json's
  // order).
  std::string hashed = xml;
  for (const auto& tex : j["textures"]) {
    const std::string f = tex["file"];
    hashed += "\n" + fs::path(f).stem().string() + "\n" + Read(t / "a" / f);
  }
  EXPECT_NE(Read(t / "a/loop.yaml").find("content hash: " + ContentHash(hashed)),
            std::string::npos);
  // Nothing left beside it.
  for (const auto& e : fs::directory_iterator(t.path())) EXPECT_EQ(e.path().filename(), "a");
}

TEST(GenerateCli, SameSeedIdenticalBytesOtherSeedOtherLayout) {
  TempDir t;
  ASSERT_EQ(RunSalsa("generate --seed 17 --out a", t.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("generate --seed 17 --out b", t.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("generate --seed 18 --out c", t.path()).exit_code, 0);
  const auto files = Files(t / "a");
  ASSERT_EQ(files, Files(t / "b"));
  for (const auto& f : files) EXPECT_EQ(Read(t / "a" / f), Read(t / "b" / f)) << f;
  EXPECT_NE(Json(t / "a/generate.json")["rooms"], Json(t / "c/generate.json")["rooms"]);
}

TEST(GenerateCli, ReplacesAnApartmentWholeAndRefusesAnyOtherFolder) {
  TempDir t;
  ASSERT_EQ(RunSalsa("generate --seed 3 --out a", t.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("generate --seed 4 --out fresh", t.path()).exit_code, 0);
  ASSERT_EQ(RunSalsa("generate --seed 4 --out a", t.path()).exit_code, 0);
  EXPECT_EQ(Json(t / "a/generate.json")["seed"], 4);
  EXPECT_EQ(Files(t / "a"), Files(t / "fresh"));  // nothing of seed 3 is left
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(t.path())) names.insert(e.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"a", "fresh"}));
  // A folder salsa generate did not write is never replaced.
  fs::create_directories(t / "mine");
  t.Write("mine/notes.txt", "keep me");
  const auto r = RunSalsa("generate --seed 4 --out mine 2>&1", t.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("refusing"), std::string::npos) << r.out;
  EXPECT_EQ(Read(t / "mine/notes.txt"), "keep me");
}

TEST(GenerateCli, BadOptionsExit2NamingThemAndWriteNothing) {
  TempDir t;
  std::vector<std::pair<std::string, std::string>> cases = {
      {"--rooms 7", "--rooms"},
      {"--rooms 1", "--rooms"},
      {"--size-m 5x9", "--size-m"},
      {"--size-m 12", "--size-m"},
      {"--size-m 12x9x3", "--size-m"},
      {"--set posters=3", "posters"},
      {"--set posters_max=many", "posters_max"},
      {"--set aliasing=yes", "aliasing"},
      {"--set posters_min=9 --set posters_max=8", "posters_min"},
      {"--set noequals", "noequals"},
  };
  for (const auto& info : sim::apartment::GenerateOptionTable()) {
    if (info.key == "aliasing") continue;
    cases.push_back({"--set " + info.key + "=-5", info.key});
    cases.push_back({"--set " + info.key + "=1e9", info.key});
  }
  for (const auto& [args, name] : cases) {
    const auto r = RunSalsa("generate --seed 1 --out x " + args + " 2>&1", t.path());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(name), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
    EXPECT_FALSE(fs::exists(t / "x")) << args;
  }
  EXPECT_EQ(RunSalsa("generate --out x 2>&1", t.path()).exit_code, 2);            // no --seed
  EXPECT_EQ(RunSalsa("generate --seed -3 --out x 2>&1", t.path()).exit_code, 2);  // not a seed
  EXPECT_TRUE(fs::is_empty(t.path()));
}

TEST(GenerateCli, AMissingImagePackageExits3NamingItAndTheInstallCommand) {
  TempDir t;
  const auto r = RunSalsa("generate --seed 1 --out x --image-root /nonexistent 2>&1", t.path());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("mate-backgrounds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("apt-get install mate-backgrounds"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(t / "x"));
  // Without photographs no package is needed.
  EXPECT_EQ(
      RunSalsa("generate --seed 1 --out x --image-root /nonexistent --set photo_share=0", t.path())
          .exit_code,
      0);
}

TEST(GenerateCli, HelpListsEveryOptionWithItsDefault) {
  TempDir t;
  const auto r = RunSalsa("generate --help", t.path());
  EXPECT_EQ(r.exit_code, 0);
  for (const auto& info : sim::apartment::GenerateOptionTable()) {
    EXPECT_NE(r.out.find(info.key), std::string::npos) << info.key;
    EXPECT_NE(r.out.find("[" + info.default_text + "]"), std::string::npos) << info.key;
  }
  EXPECT_NE(r.out.find("test = seeds 1000-1049"), std::string::npos);
}

// ------------------------------------------------------------------ validity

struct Checked {
  int features = 0;
};

int Find(std::vector<int>& p, int i) {
  return p[i] == i ? i : p[i] = Find(p, p[i]);
}

bool Overlap(const nlohmann::json& a, const nlohmann::json& b) {
  for (int k = 0; k < 3; ++k) {
    if (a["lo"][k].get<double>() >= b["hi"][k].get<double>() ||
        b["lo"][k].get<double>() >= a["hi"][k].get<double>())
      return false;
  }
  return true;
}

void CheckApartment(const fs::path& dir, std::uint64_t seed) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto j = Json(dir / "generate.json");
  // The room graph through the doors is connected.
  const int n = static_cast<int>(j["rooms"].size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& d : j["doors"])
    parent[Find(parent, d["rooms"][0])] = Find(parent, d["rooms"][1]);
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(Find(parent, i), Find(parent, 0)) << "room " << i << " unreachable";
  // No two objects intersect.
  const auto& objects = j["objects"];
  for (std::size_t a = 0; a < objects.size(); ++a)
    for (std::size_t b = a + 1; b < objects.size(); ++b)
      EXPECT_FALSE(Overlap(objects[a]["bounds"], objects[b]["bounds"]))
          << objects[a]["name"] << " and " << objects[b]["name"];

  // The scene loads with the robot and the loop passes the path check, both ways round.
  const std::vector<Override> small = {{"camera.width_px", "160"}, {"camera.height_px", "120"}};
  Scenario sc = LoadScenario(dir / "loop.yaml", small);
  sim::World world = LoadWorld(sc);  // throws InputError when the path check fails
  (void)LoadWorld(LoadScenario(dir / "loop_reverse.yaml", small));
  EXPECT_TRUE(world.warnings().empty()) << world.warnings().front();

  // The feature bodies are exactly generate.json's, and each is seen from its best view.
  std::set<std::string> listed, loaded;
  for (const auto& o : objects) {
    if (o["feature"]) listed.insert(o["name"]);
  }
  for (const auto& f : world.features()) loaded.insert(f.body_name);
  EXPECT_EQ(listed, loaded);
  for (const auto& o : objects) {
    if (!o["feature"]) continue;
    EXPECT_GE(o["visible_frames"].get<int>(), 3) << o["name"];
    const auto& v = o["best_view"];
    world.SetRobotPose(
        {v[0].get<double>(), v[1].get<double>(), v[2].get<double>() * std::numbers::pi / 180.0});
    const sim::StereoFrame frame = world.RenderStereo();
    bool seen = false;
    for (const auto& vis : frame.visible)
      seen |= world.features()[vis.feature_index].body_name == o["name"];
    EXPECT_TRUE(seen) << o["name"] << " not rendered from its best view";
  }

  // The truth grid agrees with the wall geometry: cells under every wall
  // crossing the laser plane are occupied, the middle of every doorway is free.
  const sim::TruthGrid grid = world.RasterizeTruthGrid(0.1);
  for (const auto& w : j["walls"]) {
    const auto& b = w["box"];
    if (b["lo"][2].get<double>() > 0.3 || b["hi"][2].get<double>() < 0.3) continue;
    const double x0 = b["lo"][0], y0 = b["lo"][1], x1 = b["hi"][0], y1 = b["hi"][1];
    const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const bool along_x = x1 - x0 > y1 - y0;
    const double len = along_x ? x1 - x0 : y1 - y0;
    for (double s = 0.02; s < len - 0.02; s += 0.05) {
      const double px = along_x ? x0 + s : cx, py = along_x ? cy : y0 + s;
      EXPECT_TRUE(grid.Occupied(grid.CellX(px), grid.CellY(py)))
          << w["name"] << " at " << px << ", " << py;
    }
  }
  for (const auto& d : j["doors"]) {
    const double x = d["centre"][0], y = d["centre"][1];
    EXPECT_FALSE(grid.Occupied(grid.CellX(x), grid.CellY(y))) << "doorway at " << x << ", " << y;
  }
}

TEST(GenerateValidity, FiftyTrainSeedsLoadAndCheckOut) {
  TempDir t;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const std::string out = "s" + std::to_string(seed);
    const auto r =
        RunSalsa("generate --seed " + std::to_string(seed) + " --out " + out + " 2>&1", t.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    CheckApartment(t / out, seed);
  }
}

TEST(GenerateValidity, OtherRoomCountsAndSizesCheckOut) {
  TempDir t;
  const std::vector<std::string> args = {"--rooms 2", "--rooms 4", "--rooms 5 --size-m 14x12",
                                         "--rooms 6 --size-m 16x14 --set path_max_m=60",
                                         "--set aliasing=true"};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string out = "v" + std::to_string(i);
    const auto r = RunSalsa(
        "generate --seed " + std::to_string(60 + i) + " --out " + out + " " + args[i] + " 2>&1",
        t.path());
    ASSERT_EQ(r.exit_code, 0) << args[i] << ": " << r.out;
    CheckApartment(t / out, 60 + i);
  }
}

// A generated apartment runs end to end (a short path keeps it quick) and under detect-eval.
TEST(GenerateEndToEnd, RunAndDetectEvalOnAGeneratedApartment) {
  TempDir t;
  ASSERT_EQ(RunSalsa("generate --seed 1001 --out apt", t.path()).exit_code, 0);
  const auto j = Json(t / "apt/generate.json");
  const auto& w = j["path"]["waypoints"];
  const std::string path = "'path=[[" + std::to_string(w[0][0].get<double>()) + "," +
                           std::to_string(w[0][1].get<double>()) + "],[" +
                           std::to_string(w[1][0].get<double>()) + "," +
                           std::to_string(w[1][1].get<double>()) + "]]'";
  // The default camera: the detector's defaults are for 640 x 480.
  const std::string small = " --set " + path;
  const auto run = RunSalsa("run apt/loop.yaml --out r" + small + " 2>&1", t.path());
  EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 1)
      << run.out;  // thresholds are for the whole loop
  const auto report = Json(t / "r/report.json");
  EXPECT_GT(report["metrics"]["landmarks_mapped"].get<double>(), 0);
  EXPECT_TRUE(report["metrics"]["detection_precision"].is_number());
  const auto eval = RunSalsa("detect-eval apt/loop.yaml --out e" + small + " 2>&1", t.path());
  EXPECT_EQ(eval.exit_code, 0) << eval.out;
  // false_features.csv: one row per false feature, as many as the report counts.
  const auto det = Json(t / "e/detection_report.json");
  const int false_features =
      det["metrics"]["features"].get<int>() - det["metrics"]["true_positive_features"].get<int>();
  std::istringstream csv(Read(t / "e/false_features.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line,
            "frame,t_s,x_m,y_m,heading_deg,bbox_x,bbox_y,bbox_w,bbox_h,area_px,surface,body,stereo_"
            "status,s_in,s_out,"
            "ratio,keypoints");
  int rows = 0;
  std::map<std::string, int> by_surface;
  for (; std::getline(csv, line); ++rows) {
    std::vector<std::string> cells;
    std::stringstream cell_stream(line);
    for (std::string c; std::getline(cell_stream, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 17u) << line;
    ++by_surface[cells[10]];
    EXPECT_FALSE(cells[11].empty()) << line;
    EXPECT_GT(std::stoi(cells[9]), 0) << line;
  }
  EXPECT_EQ(rows, false_features);
  for (const auto& [surface, n] : by_surface)
    EXPECT_EQ(det["false_features_on"][surface].get<int>(), n) << surface;
  // recall_by_image pools per_object by what generate.json says each object shows:
  // every object is of one object kind and one image kind, so both groupings sum
  // to per_object's frames; a poster's image has a kind, a tag or "untagged".
  ASSERT_TRUE(det.contains("recall_by_image")) << eval.out;
  const auto& by_image = det["recall_by_image"];
  int eligible = 0, detected = 0;
  for (const auto& [name, o] : det["per_object"].items()) {
    eligible += o["frames_eligible"].get<int>();
    detected += o["frames_detected"].get<int>();
  }
  for (const char* grouping : {"by_object_kind", "by_image_kind"}) {
    int e = 0, d = 0, objects = 0;
    for (const auto& [name, g] : by_image[grouping].items()) {
      e += g["frames_eligible"].get<int>();
      d += g["frames_detected"].get<int>();
      objects += g["objects"].get<int>();
    }
    EXPECT_EQ(e, eligible) << grouping;
    EXPECT_EQ(d, detected) << grouping;
    EXPECT_EQ(objects, static_cast<int>(det["per_object"].size())) << grouping;
  }
  EXPECT_TRUE(by_image["by_object_kind"].contains("poster")) << by_image.dump();
  EXPECT_FALSE(by_image["by_image_tag"].empty()) << by_image.dump();
  EXPECT_NE(eval.out.find("recall by what the objects show"), std::string::npos) << eval.out;
}

// A sweep over generated apartments: the plan makes them in the sweep folder,
// names the trials by apartment, and a second plan keeps them.
TEST(GenerateSweep, PlanMakesTheApartmentsAndKeepsThemOnReplan) {
  TempDir t;
  t.Write("spec.yaml",
          "generated: {set: train, seeds: 20-21, scenario: [loop, loop_reverse]}\nseeds: 1-2\n");
  const auto r = RunSalsa("sweep plan spec.yaml --out sw 2>&1", t.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("apartment 2/2 (seed 21, train set) generated"), std::string::npos) << r.out;
  const auto plan = Json(t / "sw/plan.json");
  ASSERT_EQ(plan["trials"].size(), 8u);
  std::set<std::string> names;
  for (const auto& tr : plan["trials"]) {
    names.insert(tr["scenario_name"]);
    EXPECT_TRUE(fs::is_regular_file(tr["scenario"].get<std::string>()));
  }
  EXPECT_EQ(names, (std::set<std::string>{"apartment_20/loop", "apartment_20/loop_reverse",
                                          "apartment_21/loop", "apartment_21/loop_reverse"}));
  // The apartments are those `salsa generate` writes.
  ASSERT_EQ(RunSalsa("generate --seed 20 --out g20", t.path()).exit_code, 0);
  for (const auto& f : Files(t / "g20"))
    EXPECT_EQ(Read(t / "g20" / f), Read(t / "sw/apartments/20" / f)) << f;
  const auto again = RunSalsa("sweep plan spec.yaml --out sw 2>&1", t.path());
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("(seed 21, train set) kept"), std::string::npos) << again.out;
  EXPECT_EQ(Json(t / "sw/plan.json")["plan_hash"], plan["plan_hash"]);
}

}  // namespace
}  // namespace salsa::harness
