#include "harness/io/csv_writer.h"

#include "harness/io/number_format.h"

namespace salsa::harness {
namespace {

std::string N(double v) {
  return FormatNumberExact(v);
}

}  // namespace

std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

std::string FormatOdometryCsv(const std::vector<OdometryRow>& rows) {
  std::string out = "t_s,drot1_rad,dtrans_m,drot2_rad\n";
  for (const OdometryRow& r : rows) {
    out += N(r.t_s) + "," + N(r.drot1_rad) + "," + N(r.dtrans_m) + "," + N(r.drot2_rad) + "\n";
  }
  return out;
}

std::string FormatObservationsCsv(const std::vector<ObservationRow>& rows) {
  std::string out =
      "t_s,frame,range_m,bearing_rad,var_range_m2,cov_range_bearing,var_bearing_rad2,landmark_id,"
      "truth_object,decision,mahalanobis_sq,descriptor_matches,range_error_m,bearing_error_rad,"
      "anchored_range_m,anchored_bearing_rad\n";
  for (const ObservationRow& r : rows) {
    out += N(r.t_s) + "," + std::to_string(r.frame) + "," + N(r.range_m) + "," + N(r.bearing_rad) +
           "," + N(r.var_range_m2) + "," + N(r.cov_range_bearing) + "," + N(r.var_bearing_rad2) +
           "," + std::to_string(r.landmark_id) + "," + CsvField(r.truth_object) + "," +
           CsvField(r.decision) + "," + N(r.mahalanobis_sq) + "," +
           std::to_string(r.descriptor_matches) + "," + N(r.range_error_m) + "," +
           N(r.bearing_error_rad) + "," + N(r.anchored_range_m) + "," + N(r.anchored_bearing_rad) +
           "\n";
  }
  return out;
}

std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows) {
  std::string out = "id,x_m,y_m,cov_xx,cov_xy,cov_yy,truth_object,error_m\n";
  for (const LandmarkRow& r : rows) {
    out += std::to_string(r.id) + "," + N(r.x_m) + "," + N(r.y_m) + "," + N(r.cov_xx) + "," +
           N(r.cov_xy) + "," + N(r.cov_yy) + "," + CsvField(r.truth_object) + "," + N(r.error_m) +
           "\n";
  }
  return out;
}

std::string FormatNeesCsv(const std::vector<NeesRow>& rows) {
  std::string out = "t_s,nees_pose\n";
  for (const NeesRow& r : rows) out += N(r.t_s) + "," + N(r.nees_pose) + "\n";
  return out;
}

}  // namespace salsa::harness
