// Shared by the sim tests: a strict fixture (any MuJoCo warning fails the
// test) and tiny inline scenes written to a temporary directory.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace salsa::sim::testing {

inline std::vector<std::string>& MujocoWarnings() {
  static std::vector<std::string> warnings;
  return warnings;
}

// Turns any MuJoCo warning raised during the test into a failure.
class StrictMujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MujocoWarnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = [](const char* msg) { MujocoWarnings().push_back(msg); };
  }
  void TearDown() override {
    mju_user_warning = previous_;
    for (const auto& w : MujocoWarnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }

 private:
  void (*previous_)(const char*) = nullptr;
};

// Writes `xml` to <tmp>/salsa_sim_test_<pid>/<name>/scene.xml and returns its path.
inline std::filesystem::path WriteScene(const std::string& name, const std::string& xml) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("salsa_sim_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(dir);
  const auto path = dir / "scene.xml";
  std::ofstream(path) << xml;
  return path;
}

// A closed 4 m x 4 m room centred on the origin: inner wall faces at x = +-2 and
// y = +-2, walls 0.1 m thick and 2.5 m high; a checkered poster on the east
// wall (feature_east, centre (1.99, 0, 1.2), front face at x = 1.985), a plain
// one on the north wall (feature_north, centre (0.5, 1.99, 1.0), front face at
// y = 1.985), a pillar (cylinder r = 0.2 at (-1, -1)) and a ceiling at z = 2.5.
inline constexpr const char* kBoxRoom = R"(
<mujoco model="box_room">
  <statistic extent="10" center="0 0 1"/>
  <visual><map znear="0.01" zfar="50"/></visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.9 0.9 0.9" rgb2="0.1 0.1 0.4"
             width="64" height="64"/>
    <material name="poster" texture="checker" texrepeat="4 4" texuniform="false"/>
  </asset>
  <worldbody>
    <light pos="0 0 2.4" dir="0 0 -1" directional="false" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="wall_e" type="box" pos="2.05 0 1.25" size="0.05 2.1 1.25" rgba="0.7 0.7 0.6 1"/>
    <geom name="wall_w" type="box" pos="-2.05 0 1.25" size="0.05 2.1 1.25" rgba="0.7 0.7 0.6 1"/>
    <geom name="wall_n" type="box" pos="0 2.05 1.25" size="2.1 0.05 1.25" rgba="0.6 0.7 0.7 1"/>
    <geom name="wall_s" type="box" pos="0 -2.05 1.25" size="2.1 0.05 1.25" rgba="0.6 0.7 0.7 1"/>
    <geom name="pillar" type="cylinder" pos="-1 -1 1.25" size="0.2 1.25" rgba="0.3 0.6 0.3 1"/>
    <geom name="ceiling" type="box" pos="0 0 2.55" size="2.1 2.1 0.05" rgba="0.9 0.9 0.9 1"/>
    <body name="feature_east" pos="1.99 0 1.2" xyaxes="0 -1 0 0 0 1">
      <geom type="box" size="0.3 0.2 0.005" material="poster"/>
    </body>
    <body name="feature_north" pos="0.5 1.99 1.0">
      <geom type="box" size="0.3 0.005 0.2" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace salsa::sim::testing
