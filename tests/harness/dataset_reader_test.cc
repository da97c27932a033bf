// The dataset reader of `salsa replay` on the tiny dataset (tiny_dataset.h):
// it reads back exactly what was written, and each kind of damage is an
// InputError naming the file; the fuzz target's seed inputs
// (tests/fuzz/corpus/dataset/) read without anything but InputError.
#include "harness/dataset_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/errors.h"
#include "tests/harness/cli_test_util.h"
#include "tests/harness/tiny_dataset.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

struct Read {
  DatasetIndex index;
  Scenario scenario;
  DatasetStreams streams;
};

Read ReadAll(const fs::path& dir) {
  Read r{ReadDatasetIndex(dir), {}, {}};
  r.scenario = LoadDatasetScenario(r.index, {});
  r.streams = ReadDatasetStreams(r.index, r.scenario);
  return r;
}

TEST(DatasetReader, ReadsTheTinyDatasetBackExactly) {
  TempDir dir;
  testing::WriteTinyDataset(dir.path(), testing::TinyDatasetFiles());
  const Read r = ReadAll(dir.path());
  EXPECT_EQ(r.index.scenario_name, "fuzz");
  EXPECT_EQ(r.scenario.name, "fuzz");
  EXPECT_EQ(r.scenario.seed, 3u);  // the recorded override
  ASSERT_EQ(r.streams.ticks.size(), 2u);
  EXPECT_EQ(r.streams.ticks[1].odometry.dtrans_m, 0.0101);
  EXPECT_EQ(r.streams.ticks[1].truth_pose.x_m, 1.01);
  EXPECT_TRUE(r.streams.ticks[0].camera);
  EXPECT_EQ(r.streams.ticks[1].camera_frame, -1);
  ASSERT_EQ(r.streams.scan_at_tick.count(0), 1u);
  const auto& scan = r.streams.scan_at_tick.at(0);
  EXPECT_EQ(scan[0], 1.5);
  EXPECT_TRUE(std::isnan(scan[1]));
  ASSERT_EQ(r.streams.objects.size(), 1u);
  EXPECT_EQ(r.streams.objects[0].name, "poster");
  EXPECT_EQ(r.streams.moved.at(1).at(0).second.y(), 1.5);
  // The PGM's top row is the highest y: cells (0, 1) free, (1, 1) occupied.
  EXPECT_TRUE(r.streams.truth_grid.Occupied(0, 1));
  EXPECT_FALSE(r.streams.truth_grid.Occupied(1, 1));
  EXPECT_FALSE(r.streams.truth_grid.Occupied(0, 0));
  EXPECT_TRUE(r.streams.truth_grid.Occupied(1, 0));
  const sim::StereoFrame f = ReadDatasetFrame(r.index, r.streams, 0, r.streams.ticks[0]);
  EXPECT_EQ(f.object_ids.type(), CV_32S);
  EXPECT_EQ(f.object_ids.at<int>(5, 5), 0);
  EXPECT_EQ(f.object_ids.at<int>(20, 20), sim::kWall);
  ASSERT_EQ(f.visible.size(), 1u);
  EXPECT_EQ(f.visible[0].pixel_area, 64);
}

TEST(DatasetReader, EachDamageIsAnInputErrorNamingTheFile) {
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"ticks.csv", ""},
      {"ticks.csv", "tick\n"},
      {"scans.csv", "scan,tick,t_s,r0,r1,r2,r3\n0,1,0,1,1,1,1\n"},  // tick 1 takes no scan
      {"frames.csv",
       "frame,tick,t_s,left,right,depth,object_ids,x_m,y_m,theta_rad\n"
       "0,0,0,../../etc/passwd,right/000000.png,depth/000000.png,object_ids/000000.png,1,1,0\n"},
      {"visible.csv",
       "frame,object,pixel_area,bbox_x,bbox_y,bbox_w,bbox_h,in_image_fraction,depth_m\n"
       "0,0,64,30,4,8,8,1,2.5\n"},  // the box leaves the image
      {"objects_moved.csv", "tick,object,x_m,y_m,z_m\n7,0,1,1,1\n"},
      {"truth_grid.pgm", "P5\n3 2\n255\n\0\0\0\0\0\0"},
      {"index.json", "[]"},
      {"left/000000.png", "\x89PNG\r\n\x1a\n"},
  };
  for (const auto& [file, bytes] : damages) {
    TempDir dir;
    testing::WriteTinyDataset(dir.path(), testing::TinyDatasetFiles());
    testing::WriteBytes(dir / file, bytes);
    try {
      const Read r = ReadAll(dir.path());
      (void)ReadDatasetFrame(r.index, r.streams, 0, r.streams.ticks[0]);
      ADD_FAILURE() << file << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

TEST(DatasetReader, AMalformedMoveNamesItsKeyInIndexJson) {
  TempDir dir;
  auto files = testing::TinyDatasetFiles();
  const auto at = files[0].bytes.find("\"moves\": []");
  ASSERT_NE(at, std::string::npos);
  files[0].bytes.replace(at, 11, R"("moves": [{"t_s": 1, "first_camera_frame": 0}])");
  testing::WriteTinyDataset(dir.path(), files);
  try {
    (void)ReadDatasetIndex(dir.path());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("index.json: moves.0.body_name is missing"),
              std::string::npos)
        << e.what();
  }
}

// The fuzz target's seed inputs (and every regression input saved there):
// the first byte picks the file, the rest is its bytes.
TEST(DatasetReader, TheFuzzCorpusReadsWithoutAnythingButInputErrors) {
  const auto files = testing::TinyDatasetFiles();
  int seeds = 0;
  for (const auto& e : fs::directory_iterator(SALSA_SOURCE_DIR "/tests/fuzz/corpus/dataset")) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::string input((std::istreambuf_iterator<char>(in)), {});
    if (input.empty()) continue;
    TempDir dir;
    testing::WriteTinyDataset(dir.path(), files);
    testing::WriteBytes(dir / files[static_cast<unsigned char>(input[0]) % files.size()].name,
                        input.substr(1));
    try {
      const Read r = ReadAll(dir.path());
      for (const auto& [tick, frame] : r.streams.frame_at_tick)
        (void)ReadDatasetFrame(r.index, r.streams, frame, r.streams.ticks[tick]);
    } catch (const InputError&) {
    }
    ++seeds;
  }
  EXPECT_GE(seeds, 9);
}

}  // namespace
}  // namespace salsa::harness
