#include "tests/harness/cli_test_util.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>

namespace salsa::harness::testing {

CommandResult RunSalsa(const std::string& args, const std::filesystem::path& cwd) {
  return RunSalsaWithPrefix("", args, cwd);
}

CommandResult RunSalsaWithPrefix(const std::string& prefix, const std::string& args,
                                 const std::filesystem::path& cwd) {
  return RunShell("cd '" + cwd.string() + "' && CI=1 " + prefix +
                  " '" SALSA_BINARY_DIR "/harness/salsa' " + args + " 2>&1");
}

CommandResult RunShell(const std::string& command) {
  CommandResult r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("salsa_test_" + std::to_string(rd()) + "_" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Spit(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

void TempDir::Write(const std::string& name, const std::string& contents) const {
  std::filesystem::create_directories((path_ / name).parent_path());
  std::ofstream(path_ / name) << contents;
}

std::string BoxRoomScene(bool with_feature) {
  std::string s = R"(<mujoco model="box_room">
  <statistic extent="5" center="2 2 1"/>
  <visual><map znear="0.01" zfar="10"/><headlight ambient="0.5 0.5 0.5" diffuse="0.5 0.5 0.5"/></visual>
  <worldbody>
    <light pos="2 2 2.4" dir="0 0 -1"/>
    <geom name="floor" type="box" size="2 2 0.01" pos="2 2 -0.01" rgba="0.6 0.6 0.6 1"/>
    <geom name="wall_south" type="box" size="2 0.05 1.25" pos="2 -0.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_north" type="box" size="2 0.05 1.25" pos="2 4.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_west" type="box" size="0.05 2 1.25" pos="-0.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_east" type="box" size="0.05 2 1.25" pos="4.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="pillar" type="box" size="0.2 0.2 1.25" pos="2 2 1.25" rgba="0.5 0.3 0.2 1"/>
)";
  if (with_feature) {
    s += R"(    <body name="feature_poster" pos="3.98 1 1.2">
      <geom type="box" size="0.01 0.4 0.3" rgba="0.9 0.1 0.1 1"/>
    </body>
)";
  }
  s += "  </worldbody>\n</mujoco>\n";
  return s;
}

std::string BoxRoomScenario(const std::string& path, const std::string& extra) {
  return "scene: room.xml\nseed: 3\nrobot:\n  start: {x_m: 1.0, y_m: 1.0, heading_deg: "
         "0}\npath:\n" +
         path + extra;
}

}  // namespace salsa::harness::testing
