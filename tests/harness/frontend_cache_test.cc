// The front-end cache: its key holds exactly the inputs of the front end, its
// frames file reads back what was written and refuses anything damaged, and an
// entry is whole or absent.
#include "harness/frontend_cache.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>

#include "harness/io/binary_io.h"
#include "harness/scenario.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kQuick = SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml";

Scenario Quick(std::vector<Override> sets = {}) {
  return LoadScenario(kQuick, sets);
}

TEST(FrontEndKey, BackEndOptionsAndSeedsShareOneKey) {
  const FrontEndKey base = FrontEndKeyFor(Quick());
  EXPECT_EQ(base.hash.size(), 16u);
  for (const auto& set : std::vector<Override>{{"seed", "7"},
                                               {"slam.ekf.alpha1", "0.05"},
                                               {"odometry.alpha2", "0.01"},
                                               {"laser.range_noise_m", "0.02"},
                                               {"grid.cell_m", "0.2"},
                                               {"oracle.known_association", "true"},
                                               {"detector.parallel", "false"}}) {
    EXPECT_EQ(FrontEndKeyFor(Quick({set})).hash, base.hash) << set.dotted_key;
  }
}

TEST(FrontEndKey, FrontEndInputsChangeTheKey) {
  const FrontEndKey base = FrontEndKeyFor(Quick());
  for (const auto& set : std::vector<Override>{{"detector.min_contrast_ratio", "1.7"},
                                               {"detector.saliency_source", "entropy"},
                                               {"detector.preset", "paper"},
                                               {"stereo.max_disparity_px", "90"},
                                               {"camera.width_px", "320"},
                                               {"drive.speed_mps", "0.33"},
                                               {"path", "[[2.5, 1.6], [3.6, 1.6]]"},
                                               {"robot.start.heading_deg", "10"},
                                               {"laser.beams", "91"}}) {
    EXPECT_NE(FrontEndKeyFor(Quick({set})).hash, base.hash) << set.dotted_key;
  }
  // The key names each input, so an entry's key.txt says what it was made of.
  EXPECT_NE(base.text.find("detector.min_contrast_ratio="), std::string::npos);
  EXPECT_NE(base.text.find("camera.width_px=640"), std::string::npos);
  EXPECT_EQ(base.text.find("detector.parallel"), std::string::npos);
  EXPECT_EQ(base.text.find("slam."), std::string::npos);
}

TEST(FrontEndKey, TheSceneFilesAreInTheKey) {
  TempDir dir;
  dir.Write("room.xml", testing::BoxRoomScene());
  dir.Write("s.yaml", testing::BoxRoomScenario());
  const std::string a = FrontEndKeyFor(LoadScenario(dir / "s.yaml")).hash;
  dir.Write("room.xml", testing::BoxRoomScene() + "\n<!-- edited -->\n");
  EXPECT_NE(FrontEndKeyFor(LoadScenario(dir / "s.yaml")).hash, a);
  // A referenced texture's bytes count too.
  const fs::path scene = SALSA_SOURCE_DIR "/scenes/three_rooms/scene.xml";
  EXPECT_EQ(SceneFilesHash(scene), SceneFilesHash(scene));
  EXPECT_NE(SceneFilesHash(scene),
            SceneFilesHash(SALSA_SOURCE_DIR "/scenes/three_rooms/scene_twin_posters.xml"));
}

TEST(FrontEndKey, FaultsThatChangeTheImagesTurnTheCacheOff) {
  EXPECT_FALSE(FrontEndCacheUnsupported(Quick()));
  EXPECT_FALSE(FrontEndCacheUnsupported(
      Quick({{"faults", "[{type: odometry_spike, at_s: 2, dtrans_m: 0.1}]"}})));
  const auto why =
      FrontEndCacheUnsupported(Quick({{"faults", "[{type: image_blur, from_s: 1, sigma_px: 2}]"}}));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("image_blur"), std::string::npos) << *why;
}

CachedFrame SampleFrame(int index) {
  CachedFrame f;
  f.camera_frame = index;
  saliency::SalientFeature s;
  s.bbox = {10, 20, 30, 40};
  s.keypoints = {cv::KeyPoint(12.5f, 22.25f, 3.0f, 45.0f, 0.02f, 3, 7)};
  s.descriptors = cv::Mat(1, 128, CV_32F);
  cv::RNG rng(index);
  rng.fill(s.descriptors, cv::RNG::UNIFORM, 0, 1);
  s.s_in = 0.5, s.s_out = 0.25, s.ratio = 2.0, s.candidate_index = 4;
  f.measured.detection.features = {s, s};
  f.measured.detection.num_keypoints = 100, f.measured.detection.num_candidates = 9;
  f.measured.detection.num_selected = 2;
  stereo::Observation o;
  o.range_m = 2.25, o.bearing_rad = -0.125;
  o.covariance << 0.01, 0.001, 0.001, 0.0004;
  o.descriptors = cv::Mat(2, 128, CV_32F);
  s.descriptors.copyTo(o.descriptors.row(0));  // the feature's row, as the stereo matcher copies it
  rng.fill(o.descriptors.row(1), cv::RNG::UNIFORM, 0, 1);  // and one that is not
  o.row_points_robot_m = {{2.0, 0.5}};
  o.point_camera_m = {0.1, 0.2, 2.3};
  o.feature_index = 1;
  f.measured.observations = {o};
  f.truth_index = {3};
  f.detection.frames = 1, f.detection.features = 2, f.detection.true_positive_features = 1;
  f.detection.per_object[3] = {1, 1, 0.0};
  f.detection.candidates = 9, f.detection.candidates_kept = 2;
  return f;
}

CachedScan SampleScan(std::int64_t tick) {
  return {tick, {1.5, std::nan("")}, {4, -1}};
}

TEST(FrontEndCacheFormat, ReadsBackWhatItWrote) {
  const std::string bytes =
      SerializeFrontEndFrames("k=1\n", {{SampleFrame(0), SampleFrame(1)}, {SampleScan(3)}});
  const auto data = ParseFrontEndFrames(bytes, "k=1\n");
  const auto& frames = data.frames;
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(data.scans.size(), 1u);
  EXPECT_EQ(data.scans[0].tick, 3);
  EXPECT_EQ(data.scans[0].hit_geoms, (std::vector<std::int32_t>{4, -1}));
  EXPECT_EQ(data.scans[0].truth_ranges_m[0], 1.5);
  EXPECT_TRUE(std::isnan(data.scans[0].truth_ranges_m[1]));
  const CachedFrame want = SampleFrame(1);
  const CachedFrame& got = frames[1];
  EXPECT_EQ(got.camera_frame, 1);
  ASSERT_EQ(got.measured.detection.features.size(), 2u);
  const auto& f = got.measured.detection.features[1];
  EXPECT_EQ(f.bbox, cv::Rect(10, 20, 30, 40));
  ASSERT_EQ(f.keypoints.size(), 1u);
  EXPECT_EQ(f.keypoints[0].pt, cv::Point2f(12.5f, 22.25f));
  EXPECT_EQ(f.keypoints[0].octave, 3);
  EXPECT_EQ(f.keypoints[0].class_id, 7);
  ASSERT_EQ(got.measured.observations.size(), 1u);
  const auto& o = got.measured.observations[0];
  EXPECT_EQ(o.range_m, 2.25);
  EXPECT_EQ(o.covariance, want.measured.observations[0].covariance);
  EXPECT_EQ(cv::norm(o.descriptors, want.measured.observations[0].descriptors, cv::NORM_INF), 0);
  EXPECT_EQ(o.row_points_robot_m, want.measured.observations[0].row_points_robot_m);
  EXPECT_EQ(o.point_camera_m, want.measured.observations[0].point_camera_m);
  EXPECT_EQ(o.feature_index, 1);
  EXPECT_EQ(got.truth_index, std::vector<int>{3});
  EXPECT_EQ(got.detection.per_object.at(3).frames_detected, 1);
  EXPECT_EQ(got.detection.candidates_kept, 2);
  EXPECT_EQ(got.measured.detection.num_keypoints, 100);
}

TEST(FrontEndCacheFormat, RefusesATruncatedCorruptedOrForeignFile) {
  const std::string bytes =
      SerializeFrontEndFrames("k=1\n", {{SampleFrame(0), SampleFrame(1)}, {SampleScan(3)}});
  for (std::size_t n :
       {std::size_t{0}, std::size_t{7}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(ParseFrontEndFrames(bytes.substr(0, n), "k=1\n"), BinaryFormatError) << n;
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_THROW(ParseFrontEndFrames(flipped, "k=1\n"), BinaryFormatError);
  EXPECT_THROW(ParseFrontEndFrames(bytes, "k=2\n"), BinaryFormatError);
  try {
    std::string other = bytes;
    other[8] = 9;  // the format version
    ParseFrontEndFrames(other, "k=1\n", /*verify_checksum=*/false);
    ADD_FAILURE() << "another format version was read";
  } catch (const BinaryFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("format version 9"), std::string::npos) << e.what();
  }
}

// The fuzz target's seed corpus is a real frames file (written by hand to the layout).
TEST(FrontEndCacheFormat, TheFuzzCorpusIsInTheFormat) {
  std::ifstream in(SALSA_SOURCE_DIR "/tests/fuzz/corpus/frontend_cache/two_frames.bin",
                   std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto data = ParseFrontEndFrames(bytes, "fuzz");
  ASSERT_EQ(data.frames.size(), 2u);
  EXPECT_EQ(data.frames[1].camera_frame, 1);
  ASSERT_EQ(data.frames[1].measured.observations.size(), 1u);
  const auto& o = data.frames[1].measured.observations[0];
  ASSERT_EQ(o.descriptors.rows, 2);  // its feature's row 0, then a row of its own
  EXPECT_EQ(
      cv::norm(o.descriptors.row(0),
               data.frames[1].measured.detection.features[0].descriptors.row(0), cv::NORM_INF),
      0);
  EXPECT_EQ(data.scans.size(), 2u);
}

// Without the checksum (the fuzz target's way in), hostile counts and values
// are still refused before anything is allocated for them.
TEST(FrontEndCacheFormat, HostileCountsAreRefusedWithoutTheChecksum) {
  ByteWriter w;
  w.PutBytes("SALSAFE\n", 8);
  w.Put<std::uint32_t>(kFrontEndCacheFormat);
  w.PutString("k");
  ByteWriter scans = w;
  w.Put<std::uint64_t>(~std::uint64_t{0});  // frames
  w.Put<std::uint64_t>(0);                  // the checksum's place
  EXPECT_THROW(ParseFrontEndFrames(w.bytes(), "k", false), BinaryFormatError);
  scans.Put<std::uint64_t>(0);  // no frames
  scans.Put<std::uint64_t>(1);  // one scan
  scans.Put<std::int64_t>(0);   // at tick 0
  scans.Put<std::uint64_t>(1);  // one beam
  scans.Put<double>(2.0);       // a range...
  scans.Put<std::int32_t>(-1);  // ...on no return
  scans.Put<std::uint64_t>(0);
  EXPECT_THROW(ParseFrontEndFrames(scans.bytes(), "k", false), BinaryFormatError);

  CachedFrame bad = SampleFrame(0);
  bad.measured.observations[0].feature_index = 5;  // there are 2 features
  EXPECT_THROW(ParseFrontEndFrames(SerializeFrontEndFrames("k", {{bad}, {}}), "k"),
               BinaryFormatError);
  bad = SampleFrame(0);
  bad.measured.observations[0].range_m = std::nan("");
  EXPECT_THROW(ParseFrontEndFrames(SerializeFrontEndFrames("k", {{bad}, {}}), "k"),
               BinaryFormatError);
}

FrontEndKey Key() {
  return {"format=test\n", "00000000000000aa"};
}

void Build(const fs::path& dir, int frames) {
  FrontEndCache cache(dir, Key());
  const cv::Mat left(24, 32, CV_8UC3, cv::Scalar(10, 200, 30));
  for (int i = 0; i < frames; ++i) cache.Add(SampleFrame(i), left);
  cache.AddScan(0, {1.0, 2.0}, {3, 3});
  cache.Commit({}, R"({"egl_platform": "surfaceless_mesa"})");
}

TEST(FrontEndCache, AnEntryIsBuiltWholeThenHit) {
  TempDir dir;
  {
    FrontEndCache cache(dir / "c", Key());
    std::string problem;
    EXPECT_FALSE(cache.Load(3, 1, &problem));
    EXPECT_EQ(problem, "");
    cache.Add(SampleFrame(0), cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(90)));
    // Not committed (the run failed): nothing is left behind.
  }
  EXPECT_TRUE(fs::is_empty(dir / "c"));
  Build(dir / "c", 3);
  FrontEndCache cache(dir / "c", Key());
  std::string problem;
  ASSERT_TRUE(cache.Load(3, 1, &problem)) << problem;
  EXPECT_TRUE(cache.hit());
  ASSERT_NE(cache.Frame(2), nullptr);
  ASSERT_NE(cache.Scan(0), nullptr);
  EXPECT_EQ(cache.Scan(0)->truth_ranges_m[1], 2.0);
  EXPECT_EQ(cache.Scan(1), nullptr);
  EXPECT_NE(cache.renderer_json().find("surfaceless_mesa"), std::string::npos);
  EXPECT_EQ(cache.Frame(3), nullptr);
  EXPECT_EQ(cache.LeftImage(1).size(), cv::Size(32, 24));
  std::ifstream key(dir / "c" / Key().hash / "key.txt");
  std::string line;
  std::getline(key, line);
  EXPECT_EQ(line, "format=test");
}

TEST(FrontEndCache, ADamagedEntryIsRemovedAndSaysWhy) {
  TempDir dir;
  const fs::path entry = dir / "c" / Key().hash;
  Build(dir / "c", 3);
  fs::resize_file(entry / "frames.bin", fs::file_size(entry / "frames.bin") - 5);
  {
    FrontEndCache cache(dir / "c", Key());
    std::string problem;
    EXPECT_FALSE(cache.Load(3, 1, &problem));
    EXPECT_NE(problem.find("checksum"), std::string::npos) << problem;
    EXPECT_FALSE(fs::exists(entry));
  }
  Build(dir / "c", 3);
  fs::remove(entry / "left/000001.jpg");
  {
    FrontEndCache cache(dir / "c", Key());
    std::string problem;
    EXPECT_FALSE(cache.Load(3, 1, &problem));
    EXPECT_NE(problem.find("000001.jpg"), std::string::npos) << problem;
  }
  Build(dir / "c", 3);
  FrontEndCache cache(dir / "c", Key());
  std::string problem;
  EXPECT_FALSE(cache.Load(4, 1, &problem));  // a run of 4 frames: this entry is not its own
  EXPECT_NE(problem.find("holds 3 frames"), std::string::npos) << problem;
}

}  // namespace
}  // namespace salsa::harness
