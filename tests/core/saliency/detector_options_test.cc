#include "core/saliency/detector_options.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace salsa::saliency {
namespace {

TEST(DetectorOptions, DefaultsAreValid) {
  EXPECT_FALSE(DetectorOptions{}.Validate().has_value());
}

TEST(DetectorOptions, PaperOptionsAreValidAndTurnEveryChoiceBeyondThePaperOff) {
  const DetectorOptions p = DetectorOptions::Paper();
  EXPECT_FALSE(p.Validate().has_value());
  EXPECT_DOUBLE_EQ(p.cluster_link_frac, 0.04);
  EXPECT_EQ(p.cluster_core_neighbours, 1);
  EXPECT_EQ(p.contour_levels, ContourLevels::kOuter);
  EXPECT_EQ(p.candidate_form, CandidateForm::kUnion);
  EXPECT_FALSE(p.scale_large_region_entropy);
  EXPECT_DOUBLE_EQ(p.min_contrast_ratio, 2.0);
  EXPECT_EQ(p.contour_only_max_vertices, 0);
  EXPECT_DOUBLE_EQ(p.contour_only_upright_tol_deg, 0.0);
  EXPECT_DOUBLE_EQ(p.contour_only_min_interior_std, 0.0);
  EXPECT_DOUBLE_EQ(p.contour_only_min_interior_chroma_std, 0.0);
  EXPECT_DOUBLE_EQ(p.contour_only_max_cluster_frac, 1.0);
}

TEST(DetectorOptions, DefaultsMatchThePaperNotes) {
  const DetectorOptions o;
  EXPECT_EQ(o.min_cluster_keypoints, 6);
  EXPECT_DOUBLE_EQ(o.sigma_hue_deg, 8.0);
  EXPECT_DOUBLE_EQ(o.sigma_sat, 12.0);
  EXPECT_DOUBLE_EQ(o.sigma_val, 12.0);
  EXPECT_EQ(o.entropy_levels, 16);
  EXPECT_DOUBLE_EQ(o.sigma_entropy_frac, 0.03);
  EXPECT_EQ(o.entropy_mode, EntropyMode::kWeighted);
  EXPECT_EQ(o.sift.nfeatures, 0);
}

// The defaults that differ from the paper's reading (PAPER_NOTES), each documented in
// detector_options.h; tuned on scenes/three_rooms/loop.yaml with `salsa detect-eval`.
TEST(DetectorOptions, DefaultsBeyondThePaper) {
  const DetectorOptions o;
  EXPECT_DOUBLE_EQ(o.cluster_link_frac, 0.03);  // the paper notes: 0.04
  EXPECT_EQ(o.cluster_core_neighbours, 10);     // 1 = the paper's single linkage
  EXPECT_EQ(o.contour_levels, ContourLevels::kAll);
  EXPECT_EQ(o.candidate_form, CandidateForm::kSplit);
  EXPECT_DOUBLE_EQ(o.contour_attach_frac, 0.5);
  EXPECT_TRUE(o.contour_only_candidates);  // with the frame rules:
  EXPECT_EQ(o.contour_only_max_vertices, 4);
  EXPECT_DOUBLE_EQ(o.contour_only_upright_tol_deg, 10.0);
  EXPECT_DOUBLE_EQ(o.contour_only_min_interior_std, 8.0);
  EXPECT_DOUBLE_EQ(o.contour_only_max_cluster_frac, 0.1);
  EXPECT_TRUE(o.scale_large_region_entropy);
  EXPECT_DOUBLE_EQ(o.min_contrast_ratio, 1.5);  // the paper notes: 2
}

struct Broken {
  std::string field;
  std::function<void(DetectorOptions&)> breaks;
};

TEST(DetectorOptions, EachBrokenFieldIsNamedWithItsValue) {
  const std::vector<Broken> cases = {
      {"sift_nfeatures", [](DetectorOptions& o) { o.sift.nfeatures = -1; }},
      {"sift_octave_layers", [](DetectorOptions& o) { o.sift.octave_layers = 0; }},
      {"sift_contrast_threshold", [](DetectorOptions& o) { o.sift.contrast_threshold = -0.1; }},
      {"sift_edge_threshold", [](DetectorOptions& o) { o.sift.edge_threshold = 0.0; }},
      {"sift_sigma", [](DetectorOptions& o) { o.sift.sigma = -1.0; }},
      {"cluster_link_frac", [](DetectorOptions& o) { o.cluster_link_frac = 0.0; }},
      {"min_cluster_keypoints", [](DetectorOptions& o) { o.min_cluster_keypoints = 0; }},
      {"cluster_core_neighbours", [](DetectorOptions& o) { o.cluster_core_neighbours = 0; }},
      {"hull_margin_px", [](DetectorOptions& o) { o.hull_margin_px = -2.0; }},
      {"canny_low", [](DetectorOptions& o) { o.canny_low = -1.0; }},
      {"canny_high", [](DetectorOptions& o) { o.canny_high = 10.0; }},
      {"close_kernel_px", [](DetectorOptions& o) { o.close_kernel_px = 0; }},
      {"min_contour_area_px", [](DetectorOptions& o) { o.min_contour_area_px = -5.0; }},
      {"max_contour_area_frac", [](DetectorOptions& o) { o.max_contour_area_frac = 1.5; }},
      {"contour_levels",
       [](DetectorOptions& o) { o.contour_levels = static_cast<ContourLevels>(5); }},
      {"candidate_form",
       [](DetectorOptions& o) { o.candidate_form = static_cast<CandidateForm>(9); }},
      {"contour_attach_frac", [](DetectorOptions& o) { o.contour_attach_frac = 0.0; }},
      {"contour_texture_frac", [](DetectorOptions& o) { o.contour_texture_frac = 1.5; }},
      {"contour_texture_max_vertices",
       [](DetectorOptions& o) { o.contour_texture_max_vertices = -1; }},
      {"contour_only_max_vertices", [](DetectorOptions& o) { o.contour_only_max_vertices = -2; }},
      {"contour_only_upright_tol_deg",
       [](DetectorOptions& o) { o.contour_only_upright_tol_deg = 91.0; }},
      {"contour_only_min_interior_std",
       [](DetectorOptions& o) { o.contour_only_min_interior_std = -1.0; }},
      {"contour_only_min_interior_chroma_std",
       [](DetectorOptions& o) { o.contour_only_min_interior_chroma_std = 1.5; }},
      {"contour_only_max_cluster_frac",
       [](DetectorOptions& o) { o.contour_only_max_cluster_frac = 1.5; }},
      {"min_saturation_for_hue", [](DetectorOptions& o) { o.min_saturation_for_hue = 300; }},
      {"sigma_hue_deg", [](DetectorOptions& o) { o.sigma_hue_deg = 0.0; }},
      {"sigma_sat", [](DetectorOptions& o) { o.sigma_sat = -3.0; }},
      {"sigma_val", [](DetectorOptions& o) { o.sigma_val = 0.0; }},
      {"entropy_levels", [](DetectorOptions& o) { o.entropy_levels = 1; }},
      {"min_region_px", [](DetectorOptions& o) { o.min_region_px = 0; }},
      {"sigma_entropy_frac", [](DetectorOptions& o) { o.sigma_entropy_frac = 0.0; }},
      {"entropy_mode", [](DetectorOptions& o) { o.entropy_mode = static_cast<EntropyMode>(7); }},
      {"ring_px", [](DetectorOptions& o) { o.ring_px = 0; }},
      {"min_contrast_ratio", [](DetectorOptions& o) { o.min_contrast_ratio = -1.0; }},
      {"min_saliency", [](DetectorOptions& o) { o.min_saliency = 2.0; }},
      {"min_surround_frac", [](DetectorOptions& o) { o.min_surround_frac = -0.1; }},
  };
  for (const Broken& c : cases) {
    DetectorOptions o;
    c.breaks(o);
    const auto error = o.Validate();
    ASSERT_TRUE(error.has_value()) << c.field;
    EXPECT_EQ(error->find(c.field + " must be"), 0u) << c.field << ": " << *error;
  }
}

// Values that pass a lower bound but ask for unbounded work: OpenCV asserts on
// a sigma of 1e308, a 100000 px ring or closing kernel does not fit in memory,
// a vanishing entropy sigma asks for a grid of 1e12 cells.
TEST(DetectorOptions, ValuesBeyondTheirLimitsAreRejectedNamingTheLimit) {
  const std::vector<Broken> cases = {
      {"sift_sigma", [](DetectorOptions& o) { o.sift.sigma = 1e308; }},
      {"sift_sigma", [](DetectorOptions& o) { o.sift.sigma = 1e-308; }},
      {"ring_px", [](DetectorOptions& o) { o.ring_px = 100000; }},
      {"close_kernel_px", [](DetectorOptions& o) { o.close_kernel_px = 100000; }},
      {"sift_octave_layers", [](DetectorOptions& o) { o.sift.octave_layers = 100000; }},
      {"sigma_entropy_frac", [](DetectorOptions& o) { o.sigma_entropy_frac = 1e-6; }},
      {"canny_high", [](DetectorOptions& o) { o.canny_high = 1e300; }},
  };
  for (const Broken& c : cases) {
    DetectorOptions o;
    c.breaks(o);
    const auto error = o.Validate();
    ASSERT_TRUE(error.has_value()) << c.field;
    EXPECT_EQ(error->find(c.field + " must be in ["), 0u) << *error;
    EXPECT_NE(error->find("(got "), std::string::npos) << *error;
  }
}

TEST(DetectorOptions, NonFiniteValuesAreRejected) {
  DetectorOptions o;
  o.sigma_hue_deg = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_NE(o.Validate()->find("sigma_hue_deg"), std::string::npos);
}

}  // namespace
}  // namespace salsa::saliency
