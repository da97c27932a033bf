#include "harness/io/tum_writer.h"

#include "tests/harness/io/temp_dir_test.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/geometry/angles.h"

namespace salsa::harness {
namespace {

using geometry::kPi;

// A fresh folder per test, removed afterwards.
class TumWriter : public testing::TempDirTest {};

TEST(FormatTumTrajectory, WritesYawAsAQuaternionAboutZ) {
  const std::string text = FormatTumTrajectory({{0.5, {1.0, -2.0, kPi / 2}}});
  EXPECT_EQ(text,
            "# timestamp tx ty tz qx qy qz qw\n"
            "0.500000 1.000000000 -2.000000000 0.000000000 0.000000000 0.000000000 0.707106781 "
            "0.707106781\n");
}

TEST(FormatTumTrajectory, WrapsHeadingSoQwIsNonNegative) {
  std::istringstream in(FormatTumTrajectory({{1.0, {0.0, 0.0, 3 * kPi / 2}}}));
  std::string header;
  std::getline(in, header);
  double t, x, y, z, qx, qy, qz, qw;
  in >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
  EXPECT_GE(qw, 0.0);
  EXPECT_NEAR(2.0 * std::atan2(qz, qw), -kPi / 2, 1e-8);
  EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-8);
}

TEST_F(TumWriter, TheFileHoldsTheFormattedText) {
  const std::vector<TimedPose> poses = {{0.0, {0, 0, 0}}, {0.1, {0.05, 0.0, 0.01}}};
  WriteTumTrajectory(dir_ / "traj.tum", poses);
  EXPECT_EQ(ReadAll(dir_ / "traj.tum"), FormatTumTrajectory(poses));
}

}  // namespace
}  // namespace salsa::harness
