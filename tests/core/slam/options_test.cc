#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/slam/ekf_options.h"
#include "core/slam/slam_options.h"

namespace salsa::slam {
namespace {

TEST(SlamOptions, DefaultsAreValid) {
  EXPECT_EQ(EkfOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(SlamOptions{}.Validate(), std::nullopt);
}

TEST(SlamOptions, DefaultAssociationGateIsChiSquare2At99Percent) {
  EXPECT_NEAR(SlamOptions{}.association_gate_chi2, 9.21, 1e-9);
  EXPECT_GT(SlamOptions{}.new_landmark_gate_chi2, SlamOptions{}.association_gate_chi2);
}

void ExpectNamed(const std::function<void(SlamOptions&)>& breakit, const std::string& field) {
  SlamOptions o;
  breakit(o);
  const auto e = o.Validate();
  ASSERT_TRUE(e.has_value()) << field;
  EXPECT_EQ(e->rfind(field + " ", 0), 0u) << *e;
}

TEST(SlamOptions, ValidateNamesTheBrokenField) {
  ExpectNamed([](SlamOptions& o) { o.ekf.alpha1 = -1; }, "ekf.alpha1");
  ExpectNamed([](SlamOptions& o) { o.ekf.alpha4 = std::nan(""); }, "ekf.alpha4");
  ExpectNamed([](SlamOptions& o) { o.ekf.min_trans_var_m2 = -1e-3; }, "ekf.min_trans_var_m2");
  ExpectNamed([](SlamOptions& o) { o.ekf.trans_var_per_m = -1e-3; }, "ekf.trans_var_per_m");
  ExpectNamed([](SlamOptions& o) { o.ekf.rot_var_per_m = std::nan(""); }, "ekf.rot_var_per_m");
  ExpectNamed([](SlamOptions& o) { o.ekf.rot_var_per_rad = -1.0; }, "ekf.rot_var_per_rad");
  ExpectNamed([](SlamOptions& o) { o.association_gate_chi2 = 0; }, "association_gate_chi2");
  ExpectNamed([](SlamOptions& o) { o.new_landmark_gate_chi2 = 5.0; }, "new_landmark_gate_chi2");
  ExpectNamed([](SlamOptions& o) { o.min_descriptor_matches = -1; }, "min_descriptor_matches");
  ExpectNamed([](SlamOptions& o) { o.descriptor_ratio = 1.5; }, "descriptor_ratio");
  ExpectNamed([](SlamOptions& o) { o.anchor_gate_chi2 = 0.0; }, "anchor_gate_chi2");
  ExpectNamed([](SlamOptions& o) { o.anchored_covariance_scale = 0.0; },
              "anchored_covariance_scale");
  ExpectNamed([](SlamOptions& o) { o.max_descriptors_per_landmark = 0; },
              "max_descriptors_per_landmark");
  ExpectNamed([](SlamOptions& o) { o.anchor_descriptors_per_landmark = 65; },
              "anchor_descriptors_per_landmark");
  ExpectNamed([](SlamOptions& o) { o.min_new_landmark_descriptors = -2; },
              "min_new_landmark_descriptors");
  ExpectNamed([](SlamOptions& o) { o.min_new_landmark_range_m = -0.1; },
              "min_new_landmark_range_m");
  ExpectNamed([](SlamOptions& o) { o.max_new_landmark_range_m = 0.1; }, "max_new_landmark_range_m");
  ExpectNamed([](SlamOptions& o) { o.min_new_landmark_separation_m = 0.0; },
              "min_new_landmark_separation_m");
  ExpectNamed([](SlamOptions& o) { o.min_new_landmark_separation_m = std::nan(""); },
              "min_new_landmark_separation_m");
  ExpectNamed([](SlamOptions& o) { o.separation_max_sight_angle_deg = 0.0; },
              "separation_max_sight_angle_deg");
  ExpectNamed([](SlamOptions& o) { o.loop_min_travel_m = -1; }, "loop_min_travel_m");
}

}  // namespace
}  // namespace salsa::slam
