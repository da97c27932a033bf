#include "harness/io/csv_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace salsa::harness {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

TEST(CsvField, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("feature_poster_a"), "feature_poster_a");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}

TEST(FormatOdometryCsv, WritesTheHeaderAndExactNumbers) {
  const double drot1 = 0.1 + 0.2;  // 0.30000000000000004
  const std::string csv = FormatOdometryCsv({{0.05, drot1, 0.0125, -1e-7}});
  const auto lines = Lines(csv);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "t_s,drot1_rad,dtrans_m,drot2_rad");
  const auto f = Split(lines[1]);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(std::strtod(f[1].c_str(), nullptr), drot1);
  EXPECT_EQ(lines[1], "0.05,0.30000000000000004,0.0125,-1e-07");
}

TEST(FormatObservationsCsv, WritesEveryColumnInTheDesignOrder) {
  ObservationRow r{.t_s = 1.5,
                   .frame = 15,
                   .range_m = 2.25,
                   .bearing_rad = -0.5,
                   .var_range_m2 = 0.01,
                   .cov_range_bearing = 0.0,
                   .var_bearing_rad2 = 1e-4,
                   .landmark_id = 3,
                   .truth_object = "feature_fridge",
                   .decision = "associated",
                   .mahalanobis_sq = 0.75,
                   .descriptor_matches = 42,
                   .range_error_m = -0.125,
                   .bearing_error_rad = 0.0625,
                   .anchored_range_m = 2.5,
                   .anchored_bearing_rad = -0.25};
  const auto lines = Lines(FormatObservationsCsv({r, ObservationRow{}}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "t_s,frame,range_m,bearing_rad,var_range_m2,cov_range_bearing,var_bearing_rad2,"
            "landmark_id,truth_object,decision,mahalanobis_sq,descriptor_matches,range_error_m,"
            "bearing_error_rad,anchored_range_m,anchored_bearing_rad");
  EXPECT_EQ(lines[1],
            "1.5,15,2.25,-0.5,0.01,0,1e-04,3,feature_fridge,associated,0.75,42,-0.125,0.0625,2.5,"
            "-0.25");
  EXPECT_EQ(lines[2], "0,0,0,0,0,0,0,-1,none,invalid_measurement,-1,0,nan,nan,nan,nan");
}

TEST(FormatLandmarksCsv, WritesNanForAFalseLandmarksError) {
  const auto lines =
      Lines(FormatLandmarksCsv({{.id = 2,
                                 .x_m = 1.0,
                                 .y_m = -2.0,
                                 .cov_xx = 0.01,
                                 .cov_xy = 0.0,
                                 .cov_yy = 0.02,
                                 .truth_object = "none",
                                 .error_m = std::numeric_limits<double>::quiet_NaN()}}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "id,x_m,y_m,cov_xx,cov_xy,cov_yy,truth_object,error_m");
  EXPECT_EQ(lines[1], "2,1,-2,0.01,0,0.02,none,nan");
}

}  // namespace
}  // namespace salsa::harness
