// The scenario's faults: list, parsed strictly.
#include "harness/fault_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harness/errors.h"
#include "harness/scenario.h"

namespace salsa::harness {
namespace {

std::string With(const std::string& faults) {
  return "scene: scene.xml\nrobot:\n  start: {x_m: 1.0, y_m: 2.0, heading_deg: 0}\npath:\n"
         "  - [2.0, 2.0]\nfaults:\n" +
         faults;
}

std::string ErrorOf(const std::string& faults) {
  try {
    ParseScenario(With(faults), "dir/s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSpec, EveryTypeParsesWithItsKeys) {
  const Scenario s = ParseScenario(With(R"(
  - {type: camera_dropout, from_s: 1, to_s: 2}
  - {type: frozen_frames, from_s: 3}
  - {type: laser_dropout, from_s: 0, to_s: 1.5}
  - {type: laser_spurious, from_s: 2, fraction: 0.1}
  - {type: image_noise, from_s: 0, sigma: 5}
  - {type: image_blur, from_s: 0, to_s: 9, sigma_px: 1.5}
  - {type: light_dim, from_s: 4, factor: 0.5}
  - {type: object_moved, at_s: 5, body: feature_a, dx_m: 0.5}
  - {type: kidnap, at_s: 6, carried_s: 2}
  - {type: odometry_spike, at_s: 7, drot_deg: -10}
  - {type: wheel_slip, from_s: 8, to_s: 9, factor: 1.3}
)"),
                                   "dir/s.yaml");
  ASSERT_EQ(s.faults.size(), AllFaultTypes().size());
  for (std::size_t i = 0; i < s.faults.size(); ++i) EXPECT_EQ(s.faults[i].type, AllFaultTypes()[i]);
  EXPECT_DOUBLE_EQ(s.faults[0].to_s, 2.0);
  EXPECT_TRUE(std::isinf(s.faults[1].to_s));  // to the end
  EXPECT_DOUBLE_EQ(s.faults[3].fraction, 0.1);
  EXPECT_DOUBLE_EQ(s.faults[5].sigma, 1.5);
  EXPECT_EQ(s.faults[7].body, "feature_a");
  EXPECT_DOUBLE_EQ(s.faults[7].dx_m, 0.5);
  EXPECT_DOUBLE_EQ(s.faults[7].dy_m, 0.0);
  EXPECT_TRUE(s.faults[8].OneTick());
  EXPECT_DOUBLE_EQ(s.faults[8].from_s, 6.0);
  EXPECT_DOUBLE_EQ(s.faults[9].drot_deg, -10.0);
  EXPECT_DOUBLE_EQ(s.faults[10].factor, 1.3);
}

TEST(FaultSpec, NoFaultsByDefault) {
  const Scenario s = ParseScenario(
      "scene: scene.xml\nrobot:\n  start: {x_m: 1.0, y_m: 2.0, heading_deg: 0}\npath:\n"
      "  - [2.0, 2.0]\n",
      "dir/s.yaml");
  EXPECT_TRUE(s.faults.empty());
}

TEST(FaultSpec, BadFaultsAreInputErrorsNamingTheItemAndKey) {
  EXPECT_EQ(ErrorOf("  - {type: earthquake, from_s: 1}"),
            "dir/s.yaml: faults[0].type: must be one of camera_dropout, frozen_frames, "
            "laser_dropout, laser_spurious, image_noise, image_blur, light_dim, object_moved, "
            "kidnap, odometry_spike, wheel_slip, got 'earthquake'");
  EXPECT_EQ(ErrorOf("  - {from_s: 1}"),
            "dir/s.yaml: faults[0].type: is required (the kind of fault)");
  EXPECT_EQ(ErrorOf("  - {type: camera_dropout}"),
            "dir/s.yaml: faults[0].from_s: is required for this fault type");
  EXPECT_EQ(ErrorOf("  - {type: camera_dropout, from_s: 3, to_s: 2}"),
            "dir/s.yaml: faults[0].to_s: must be after from_s = 3 (got 2)");
  EXPECT_EQ(ErrorOf("  - {type: camera_dropout, from_s: 1, sigma: 3}"),
            "dir/s.yaml: faults[0].sigma: unknown key");
  EXPECT_EQ(ErrorOf("  - {type: kidnap, from_s: 1, carried_s: 2}"),
            "dir/s.yaml: faults[0].at_s: is required for this fault type");
  EXPECT_EQ(ErrorOf("  - {type: image_noise, from_s: 0, sigma: 300}"),
            "dir/s.yaml: faults[0].sigma must be in (0, 128] (got 300)");
  EXPECT_EQ(ErrorOf("  - {type: laser_spurious, from_s: 0, fraction: 0}"),
            "dir/s.yaml: faults[0].fraction must be in (0, 1] (got 0)");
  EXPECT_EQ(ErrorOf("  - {type: object_moved, at_s: 1, body: chair, dx_m: 1}"),
            "dir/s.yaml: faults[0].body: must name a feature_ body, got 'chair'");
  EXPECT_EQ(ErrorOf("  - {type: object_moved, at_s: 1, body: feature_a}"),
            "dir/s.yaml: faults[0].dx_m: dx_m and dy_m are both 0: the object would not move");
  EXPECT_EQ(ErrorOf("  - {type: odometry_spike, at_s: 1}"),
            "dir/s.yaml: faults[0].dtrans_m: dtrans_m and drot_deg are both 0: the spike would "
            "add nothing");
  EXPECT_EQ(ErrorOf("  - {type: kidnap, at_s: -1, carried_s: 2}"),
            "dir/s.yaml: faults[0].at_s must be in [0, 1000000] (got -1)");
  EXPECT_EQ(ErrorOf("  {type: kidnap}"),
            "dir/s.yaml: faults: must be a list of faults ({type: ..., ...}), got <a mapping>");
  EXPECT_EQ(ErrorOf("  - kidnap"),
            "dir/s.yaml: faults[0]: must be a mapping {type: ..., ...}, got 'kidnap'");
}

TEST(FaultSpec, ActiveAndFiringTicks) {
  Fault interval;
  interval.from_s = 1.0;
  interval.to_s = 2.0;
  EXPECT_FALSE(interval.ActiveAt(0.98));
  EXPECT_TRUE(interval.ActiveAt(1.0));
  EXPECT_TRUE(interval.ActiveAt(1.98));
  EXPECT_FALSE(interval.ActiveAt(2.0));
  Fault once;
  once.type = FaultType::kKidnap;
  once.from_s = 0.3;  // not a whole tick at 50 Hz... 0.3 * 50 = 15 (inexactly in binary)
  EXPECT_EQ(once.FiringTick(50.0), 15);
  once.from_s = 0.301;
  EXPECT_EQ(once.FiringTick(50.0), 16);
  once.from_s = 0.0;
  EXPECT_EQ(once.FiringTick(50.0), 0);
  EXPECT_EQ(once.Describe(3), "faults[3] (kidnap at 0 s)");
  EXPECT_EQ(interval.Describe(0), "faults[0] (camera_dropout from 1 s to 2 s)");
}

}  // namespace
}  // namespace salsa::harness
