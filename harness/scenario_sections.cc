#include "harness/scenario_sections.h"

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "core/options_message.h"
#include "harness/errors.h"

namespace salsa::harness {
namespace {

// An enum field spelled as one of `names` in YAML.
template <typename E>
void EnumField(YamlSection& s, const char* key, E* value,
               const std::vector<std::pair<const char*, E>>& names) {
  s.Custom(key, [&](const YAML::Node& n, const std::string& dotted) {
    std::string allowed;
    for (const auto& [name, v] : names) {
      if (n.IsScalar() && n.Scalar() == name) {
        *value = v;
        return;
      }
      allowed += std::string(allowed.empty() ? "" : ", ") + name;
    }
    s.Fail(dotted, "must be one of " + allowed + ", got " + Describe(n));
  });
  if (s.recording()) {
    for (const auto& [name, v] : names)
      if (v == *value) s.Record(key, name);
  }
}

}  // namespace

void BindCamera(YamlSection& s, sim::StereoCameraOptions* o) {
  s.Field("width_px", &o->width_px);
  s.Field("height_px", &o->height_px);
  s.Field("fovy_deg", &o->fovy_deg);
  s.Field("baseline_m", &o->baseline_m);
  s.Field("height_m", &o->height_m);
  s.Field("rate_hz", &o->rate_hz);
  s.Field("shadows", &o->shadows);
  s.Field("reflections", &o->reflections);
}

void BindLaser(YamlSection& s, sim::LaserOptions* o) {
  s.Field("beams", &o->beams);
  s.Field("fov_deg", &o->fov_deg);
  s.Field("max_range_m", &o->max_range_m);
  s.Field("range_noise_m", &o->range_noise_m);
  s.Field("height_m", &o->height_m);
  s.Field("rate_hz", &o->rate_hz);
}

void BindOdometry(YamlSection& s, sim::OdometryOptions* o) {
  s.Field("alpha1", &o->alpha1);
  s.Field("alpha2", &o->alpha2);
  s.Field("alpha3", &o->alpha3);
  s.Field("alpha4", &o->alpha4);
  s.Field("scale_error", &o->scale_error);
  s.Field("heading_drift_rad_per_m", &o->heading_drift_rad_per_m);
}

void BindDrive(YamlSection& s, sim::DriveOptions* o) {
  s.Field("speed_mps", &o->speed_mps);
  s.Field("turn_rate_dps", &o->turn_rate_dps);
  s.Field("tick_hz", &o->tick_hz);
}

void BindDetector(YamlSection& s, saliency::DetectorOptions* o) {
  // The starting point the other keys change, wherever it stands in the
  // section: `defaults`, or `paper` (DetectorOptions::Paper(): the paper's
  // reading, every choice beyond it off). `parallel` is kept: it is threading.
  enum class Preset { kDefaults, kPaper };
  Preset preset = Preset::kDefaults;
  EnumField<Preset>(s, "preset", &preset,
                    {{"defaults", Preset::kDefaults}, {"paper", Preset::kPaper}});
  if (preset == Preset::kPaper) {
    const bool parallel = o->parallel;
    *o = saliency::DetectorOptions::Paper();
    o->parallel = parallel;
  }
  // SIFT for both images of the pair (the stereo matcher's right image too).
  s.Field("sift_nfeatures", &o->sift.nfeatures);
  s.Field("sift_octave_layers", &o->sift.octave_layers);
  s.Field("sift_contrast_threshold", &o->sift.contrast_threshold);
  s.Field("sift_edge_threshold", &o->sift.edge_threshold);
  s.Field("sift_sigma", &o->sift.sigma);
  s.Field("cluster_link_frac", &o->cluster_link_frac);
  s.Field("min_cluster_keypoints", &o->min_cluster_keypoints);
  s.Field("cluster_core_neighbours", &o->cluster_core_neighbours);
  s.Field("hull_margin_px", &o->hull_margin_px);
  s.Field("canny_low", &o->canny_low);
  s.Field("canny_high", &o->canny_high);
  s.Field("canny_colour", &o->canny_colour);
  s.Field("close_kernel_px", &o->close_kernel_px);
  s.Field("min_contour_area_px", &o->min_contour_area_px);
  s.Field("max_contour_area_frac", &o->max_contour_area_frac);
  EnumField<saliency::ContourLevels>(
      s, "contour_levels", &o->contour_levels,
      {{"outer", saliency::ContourLevels::kOuter}, {"all", saliency::ContourLevels::kAll}});
  EnumField<saliency::CandidateForm>(
      s, "candidate_form", &o->candidate_form,
      {{"union", saliency::CandidateForm::kUnion}, {"split", saliency::CandidateForm::kSplit}});
  s.Field("contour_attach_frac", &o->contour_attach_frac);
  s.Field("contour_texture_frac", &o->contour_texture_frac);
  s.Field("contour_texture_max_vertices", &o->contour_texture_max_vertices);
  s.Field("contour_only_max_vertices", &o->contour_only_max_vertices);
  s.Field("contour_only_upright_tol_deg", &o->contour_only_upright_tol_deg);
  s.Field("contour_only_min_interior_std", &o->contour_only_min_interior_std);
  s.Field("contour_only_min_interior_chroma_std", &o->contour_only_min_interior_chroma_std);
  s.Field("contour_only_max_cluster_frac", &o->contour_only_max_cluster_frac);
  s.Field("contour_only_candidates", &o->contour_only_candidates);
  s.Field("min_saturation_for_hue", &o->min_saturation_for_hue);
  s.Field("sigma_hue_deg", &o->sigma_hue_deg);
  s.Field("sigma_sat", &o->sigma_sat);
  s.Field("sigma_val", &o->sigma_val);
  s.Field("entropy_levels", &o->entropy_levels);
  s.Field("min_region_px", &o->min_region_px);
  s.Field("sigma_entropy_frac", &o->sigma_entropy_frac);
  s.Field("scale_large_region_entropy", &o->scale_large_region_entropy);
  EnumField<saliency::EntropyMode>(
      s, "entropy_mode", &o->entropy_mode,
      {{"weighted", saliency::EntropyMode::kWeighted},
       {"normalised_shannon", saliency::EntropyMode::kNormalisedShannon}});
  EnumField<saliency::SaliencySource>(
      s, "saliency_source", &o->saliency_source,
      {{"paper", saliency::SaliencySource::kPaper},
       {"uniformity", saliency::SaliencySource::kUniformity},
       {"entropy", saliency::SaliencySource::kEntropy},
       {"spectral_residual", saliency::SaliencySource::kSpectralResidual},
       {"fine_grained", saliency::SaliencySource::kFineGrained}});
  s.Field("ring_px", &o->ring_px);
  s.Field("min_contrast_ratio", &o->min_contrast_ratio);
  s.Field("min_saliency", &o->min_saliency);
  s.Field("min_surround_frac", &o->min_surround_frac);
  s.Field("parallel", &o->parallel);
}

void BindStereo(YamlSection& s, stereo::StereoOptions* o) {
  s.Field("max_row_diff_px", &o->max_row_diff_px);
  s.Field("min_disparity_px", &o->min_disparity_px);
  s.Field("max_disparity_px", &o->max_disparity_px);
  s.Field("ratio_test", &o->ratio_test);
  s.Field("accept_single_candidate", &o->accept_single_candidate);
  s.Field("max_descriptor_distance", &o->max_descriptor_distance);
  s.Field("unique_right_matches", &o->unique_right_matches);
  s.Field("min_stereo_matches", &o->min_stereo_matches);
  s.Field("diagnose_negative_disparity", &o->diagnose_negative_disparity);
  EnumField<stereo::MedianSpace>(s, "median_space", &o->median_space,
                                 {{"pixel_disparity", stereo::MedianSpace::kPixelDisparity},
                                  {"camera_point", stereo::MedianSpace::kCameraPoint}});
  EnumField<stereo::FeaturePoint>(
      s, "feature_point", &o->feature_point,
      {{"region_ray_centroid", stereo::FeaturePoint::kRegionRayCentroid},
       {"region_plane_centroid", stereo::FeaturePoint::kRegionPlaneCentroid},
       {"region_centroid", stereo::FeaturePoint::kRegionCentroid},
       {"matched_keypoints", stereo::FeaturePoint::kMatchedKeypoints}});
  s.Field("plane_min_matches", &o->plane_min_matches);
  s.Field("border_margin_px", &o->border_margin_px);
  s.Field("max_surface_tilt_deg", &o->max_surface_tilt_deg);
  s.Field("max_plane_rms_px", &o->max_plane_rms_px);
  s.Field("min_range_m", &o->min_range_m);
  s.Field("max_range_m", &o->max_range_m);
  s.Field("disparity_sigma_px", &o->disparity_sigma_px);
  s.Field("pixel_sigma_px", &o->pixel_sigma_px);
  s.Field("region_sigma_px", &o->region_sigma_px);
  s.Field("centroid_offset_weight", &o->centroid_offset_weight);
  EnumField<stereo::PointCovarianceModel>(
      s, "covariance_model", &o->covariance_model,
      {{"single_point", stereo::PointCovarianceModel::kSinglePoint},
       {"median_of_matches", stereo::PointCovarianceModel::kMedianOfMatches}});
  s.Field("spread_weight", &o->spread_weight);
  s.Field("covariance_scale", &o->covariance_scale);
  s.Field("range_sigma_floor_m", &o->range_sigma_floor_m);
  s.Field("bearing_sigma_floor_rad", &o->bearing_sigma_floor_rad);
  if (s.Has("sift"))
    s.Fail(s.Key("sift"),
           "SIFT is set once, for both images, by detector.sift_* (sift_nfeatures, "
           "sift_octave_layers, "
           "sift_contrast_threshold, sift_edge_threshold, sift_sigma)");
}

void BindSlam(YamlSection& s, slam::SlamOptions* o) {
  s.Section("ekf", [&](YamlSection& e) {
    e.Field("alpha1", &o->ekf.alpha1);
    e.Field("alpha2", &o->ekf.alpha2);
    e.Field("alpha3", &o->ekf.alpha3);
    e.Field("alpha4", &o->ekf.alpha4);
    e.Field("min_rot_var_rad2", &o->ekf.min_rot_var_rad2);
    e.Field("min_trans_var_m2", &o->ekf.min_trans_var_m2);
    e.Field("trans_var_per_m", &o->ekf.trans_var_per_m);
    e.Field("rot_var_per_m", &o->ekf.rot_var_per_m);
    e.Field("rot_var_per_rad", &o->ekf.rot_var_per_rad);
    e.Field("estimate_odometry_bias", &o->ekf.estimate_odometry_bias);
    e.Field("scale_bias_prior_sigma", &o->ekf.scale_bias_prior_sigma);
    e.Field("heading_bias_prior_sigma_rad_per_m", &o->ekf.heading_bias_prior_sigma_rad_per_m);
    e.Field("scale_bias_var_per_m", &o->ekf.scale_bias_var_per_m);
    e.Field("heading_bias_var_per_m", &o->ekf.heading_bias_var_per_m);
  });
  s.Field("association_gate_chi2", &o->association_gate_chi2);
  s.Field("new_landmark_gate_chi2", &o->new_landmark_gate_chi2);
  s.Field("min_descriptor_matches", &o->min_descriptor_matches);
  s.Field("new_landmark_max_gated_matches", &o->new_landmark_max_gated_matches);
  s.Field("descriptor_ratio", &o->descriptor_ratio);
  s.Field("track_min_descriptor_matches", &o->track_min_descriptor_matches);
  s.Field("track_max_travel_m", &o->track_max_travel_m);
  s.Field("anchor_gate_chi2", &o->anchor_gate_chi2);
  s.Field("anchored_measurement", &o->anchored_measurement);
  s.Field("anchored_covariance_scale", &o->anchored_covariance_scale);
  s.Field("anchored_spread_covariance", &o->anchored_spread_covariance);
  s.Field("max_descriptors_per_landmark", &o->max_descriptors_per_landmark);
  s.Field("anchor_descriptors_per_landmark", &o->anchor_descriptors_per_landmark);
  s.Field("min_new_landmark_descriptors", &o->min_new_landmark_descriptors);
  s.Field("min_new_landmark_range_m", &o->min_new_landmark_range_m);
  s.Field("max_new_landmark_range_m", &o->max_new_landmark_range_m);
  s.Field("min_new_landmark_separation_m", &o->min_new_landmark_separation_m);
  s.Field("separation_max_sight_angle_deg", &o->separation_max_sight_angle_deg);
  s.Field("loop_min_travel_m", &o->loop_min_travel_m);
  EnumField<slam::SmootherHistory>(s, "smoother_history", &o->smoother_history,
                                   {{"none", slam::SmootherHistory::kNone},
                                    {"pose_marginal", slam::SmootherHistory::kPoseMarginal},
                                    {"map_conditioned", slam::SmootherHistory::kMapConditioned}});
}

void BindGrid(YamlSection& s, mapping::GridOptions* o) {
  s.Field("cell_m", &o->cell_m);
  if (s.Has("margin_m"))
    s.Fail(s.Key("margin_m"),
           "not a scenario key: a run's maps cover the truth grid's extent (the scene at the laser "
           "plane), so that every map is scored cell for cell against it");
  s.Field("log_odds_hit", &o->log_odds_hit);
  s.Field("log_odds_miss", &o->log_odds_miss);
  s.Field("log_odds_min", &o->log_odds_min);
  s.Field("log_odds_max", &o->log_odds_max);
  s.Field("occupied_threshold", &o->occupied_threshold);
  s.Field("free_threshold", &o->free_threshold);
  s.Field("update_cell_once_per_scan", &o->update_cell_once_per_scan);
  s.Field("clear_on_no_return", &o->clear_on_no_return);
}

namespace {

// A number bound from `key` of item `s`, required or optional, in `range`.
void FaultNumber(YamlSection& s, const char* key, double* value, core::Range range, bool required) {
  if (required && !s.Has(key)) s.Fail(s.Key(key), "is required for this fault type");
  s.Field(key, value);
  if (s.Has(key)) {
    if (auto err = core::OutOfRange(s.Key(key), *value, range))
      throw InputError(s.file().string() + ": " + *err);
  }
}

void BindFault(YamlSection& s, Fault* f) {
  if (!s.Has("type")) s.Fail(s.Key("type"), "is required (the kind of fault)");
  std::vector<std::pair<const char*, FaultType>> names;
  std::vector<std::string> spelled;  // keeps the names' storage alive
  for (FaultType t : AllFaultTypes()) spelled.emplace_back(FaultTypeName(t));
  for (std::size_t i = 0; i < spelled.size(); ++i)
    names.push_back({spelled[i].c_str(), AllFaultTypes()[i]});
  EnumField<FaultType>(s, "type", &f->type, names);
  constexpr double kMaxTime_s = 1e6;  // beyond any run (kMaxTicks at 50 Hz is 6e4 s)
  if (f->OneTick()) {
    FaultNumber(s, "at_s", &f->from_s, core::Closed(0, kMaxTime_s), true);
    f->to_s = f->from_s;
  } else {
    FaultNumber(s, "from_s", &f->from_s, core::Closed(0, kMaxTime_s), true);
    FaultNumber(s, "to_s", &f->to_s, core::Closed(0, kMaxTime_s), false);
    if (!(f->to_s > f->from_s))
      s.Fail(s.Key("to_s"),
             fmt::format("must be after from_s = {:g} (got {:g})", f->from_s, f->to_s));
  }
  switch (f->type) {
    case FaultType::kCameraDropout:
    case FaultType::kFrozenFrames:
    case FaultType::kLaserDropout:
      break;
    case FaultType::kLaserSpurious:
      FaultNumber(s, "fraction", &f->fraction, core::OpenLow(0, 1), true);
      break;
    case FaultType::kImageNoise:
      FaultNumber(s, "sigma", &f->sigma, core::OpenLow(0, 128), true);
      break;
    case FaultType::kImageBlur:
      FaultNumber(s, "sigma_px", &f->sigma, core::OpenLow(0, 20), true);
      break;
    case FaultType::kLightDim:
      FaultNumber(s, "factor", &f->factor, core::Closed(0, 2), true);
      break;
    case FaultType::kWheelSlip:
      FaultNumber(s, "factor", &f->factor, core::Closed(0, 10), true);
      break;
    case FaultType::kObjectMoved:
      if (!s.Has("body")) s.Fail(s.Key("body"), "is required (a feature_ body of the scene)");
      s.Field("body", &f->body);
      if (f->body.rfind("feature_", 0) != 0)
        s.Fail(s.Key("body"), "must name a feature_ body, got '" + f->body + "'");
      FaultNumber(s, "dx_m", &f->dx_m, core::Closed(-5, 5), false);
      FaultNumber(s, "dy_m", &f->dy_m, core::Closed(-5, 5), false);
      if (f->dx_m == 0 && f->dy_m == 0)
        s.Fail(s.Key("dx_m"), "dx_m and dy_m are both 0: the object would not move");
      break;
    case FaultType::kKidnap:
      FaultNumber(s, "carried_s", &f->carried_s, core::OpenLow(0, 600), true);
      break;
    case FaultType::kOdometrySpike:
      FaultNumber(s, "dtrans_m", &f->dtrans_m, core::Closed(0, 5), false);
      FaultNumber(s, "drot_deg", &f->drot_deg, core::Closed(-180, 180), false);
      if (f->dtrans_m == 0 && f->drot_deg == 0)
        s.Fail(s.Key("dtrans_m"), "dtrans_m and drot_deg are both 0: the spike would add nothing");
      break;
  }
  s.Finish();  // a key another fault type takes is an error here
}

}  // namespace

void BindFaults(YamlSection& top, std::vector<Fault>* faults) {
  top.Custom("faults", [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence())
      top.Fail(key, "must be a list of faults ({type: ..., ...}), got " + Describe(n));
    if (n.size() > 64) top.Fail(key, fmt::format("lists {} faults; at most 64", n.size()));
    faults->clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string ik = fmt::format("{}[{}]", key, i);
      if (!n[i].IsMap()) top.Fail(ik, "must be a mapping {type: ..., ...}, got " + Describe(n[i]));
      YamlSection item(n[i], ik, top.file());
      Fault f;
      BindFault(item, &f);
      faults->push_back(f);
    }
  });
}

}  // namespace salsa::harness
