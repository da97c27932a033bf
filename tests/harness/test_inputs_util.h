// Small inputs for the CLI tests: a quick scenario in testing::BoxRoomScene()
// and a synthetic image with something for the detector to find.
#pragma once

#include <filesystem>
#include <string>

namespace salsa::harness::testing {

// A scenario on scene `scene` (written beside it by the test) at 320x240 that
// passes its one threshold; `extra_waypoints` lengthens the path ("  - [1.0, 3.0]\n").
std::string QuickBoxScenario(const std::string& scene = "room.xml",
                             const std::string& extra_waypoints = "");

// Writes room.xml and s.yaml (QuickBoxScenario) into dir.
void WriteQuickBoxRun(const std::filesystem::path& dir);

// A width x height 8-bit BGR picture of coloured rectangles on a textured
// background, written with cv::imwrite (format by extension).
void WriteTestImage(const std::filesystem::path& file, int width, int height);

}  // namespace salsa::harness::testing
