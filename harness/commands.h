// The `salsa` subcommands. Each returns its exit code (errors.h) or throws
// InputError / EnvironmentError, caught once in main.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/overrides.h"

namespace salsa::harness {

struct CommonArgs {
  std::filesystem::path scenario;   // the scenario file
  std::filesystem::path out_dir;    // where outputs go (created; reused if it exists)
  std::vector<Override> overrides;  // --set key=value, in order
};

struct RenderArgs {
  CommonArgs common;
  std::string at;  // "x,y,heading_deg"
};
int RunRender(const RenderArgs& args);

int RunRecord(const CommonArgs& args);

struct DetectArgs {
  std::filesystem::path image;
  std::filesystem::path out_dir;
  std::filesystem::path scenario;   // optional: take the detector section from it
  std::vector<Override> overrides;
};
int RunDetect(const DetectArgs& args);

int RunDetectEval(const CommonArgs& args);

int RunScenario(const CommonArgs& args);

}  // namespace salsa::harness
