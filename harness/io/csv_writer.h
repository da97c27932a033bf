// The measurement logs written beside report.json (DESIGN.md), so that any
// other EKF-SLAM back-end can be run on exactly the same measurements, and the
// final landmark map. Header line first; doubles in their shortest exact form
// (FormatNumberExact: reads back bit for bit, so a replay sees exactly what the
// filter saw; NaN "nan"), so the same run gives the same bytes; text fields
// quoted (RFC 4180) only when they hold a comma, a quote or a line break.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

// odometry.csv: t_s,drot1_rad,dtrans_m,drot2_rad — every increment fed to the filter.
struct OdometryRow {
  double t_s = 0.0;
  double drot1_rad = 0.0;
  double dtrans_m = 0.0;
  double drot2_rad = 0.0;
};

// observations.csv:
// t_s,frame,range_m,bearing_rad,var_range_m2,cov_range_bearing,var_bearing_rad2,landmark_id,truth_object,
// decision,mahalanobis_sq,descriptor_matches,range_error_m,bearing_error_rad,anchored_range_m,
// anchored_bearing_rad
// — every observation the filter received; landmark_id -1 when none, a new
// landmark's new id; truth_object "none" when on no feature object. The next
// three columns (after DESIGN.md's nine) say why: the association decision
// (slam::DecisionName), the squared Mahalanobis distance at gating (against the
// chosen landmark, else the nearest; -1 with no landmarks) and the descriptor
// matches (with the chosen landmark, else the most with any gated one). The last
// two are the measurement's error against the truth object's range and bearing
// from the true pose (as stereo_metrics.h; nan when truth_object is "none").
// The anchored pair is the (range, bearing) the filter's update used in place of
// the observation's own (slam.anchored_measurement); nan when it used its own.
struct ObservationRow {
  double t_s = 0.0;
  int frame = 0;
  double range_m = 0.0;
  double bearing_rad = 0.0;
  double var_range_m2 = 0.0;
  double cov_range_bearing = 0.0;  // m·rad
  double var_bearing_rad2 = 0.0;
  int landmark_id = -1;
  std::string truth_object = "none";
  std::string decision = "invalid_measurement";
  double mahalanobis_sq = -1.0;
  int descriptor_matches = 0;
  double range_error_m = std::numeric_limits<double>::quiet_NaN();
  double bearing_error_rad = std::numeric_limits<double>::quiet_NaN();
  double anchored_range_m = std::numeric_limits<double>::quiet_NaN();
  double anchored_bearing_rad = std::numeric_limits<double>::quiet_NaN();
};

// landmarks.csv: id,x_m,y_m,cov_xx,cov_xy,cov_yy,truth_object,error_m — the
// final map; error_m is the distance to the labelled object (nan if "none").
struct LandmarkRow {
  int id = -1;
  double x_m = 0.0;
  double y_m = 0.0;
  double cov_xx = 0.0;  // m^2
  double cov_xy = 0.0;  // m^2
  double cov_yy = 0.0;  // m^2
  std::string truth_object = "none";
  double error_m = 0.0;
};

// A text field as RFC 4180 wants it.
std::string CsvField(std::string_view text);

std::string FormatOdometryCsv(const std::vector<OdometryRow>& rows);
std::string FormatObservationsCsv(const std::vector<ObservationRow>& rows);
std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows);

// nees_pose.csv: t_s,nees_pose — the pose NEES of every tick (consistency.h;
// inf when the covariance is not positive definite), for Monte-Carlo ANEES
// over the trials of a sweep.
struct NeesRow {
  double t_s = 0.0;
  double nees_pose = 0.0;
};
std::string FormatNeesCsv(const std::vector<NeesRow>& rows);

}  // namespace salsa::harness
