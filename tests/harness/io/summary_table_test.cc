#include "harness/io/summary_table.h"

#include <gtest/gtest.h>

namespace salsa::harness {
namespace {

TEST(FormatSummaryTable, ListsEveryMetricWithItsBoundAndResult) {
  const std::map<std::string, double> metrics = {
      {"ate_rmse_m", 0.12}, {"detection_recall", 0.9}, {"landmarks_mapped", 9}};
  const std::string table = FormatSummaryTable(
      metrics, {{"ate_rmse_m", std::nullopt, 0.1}, {"detection_recall", 0.8, std::nullopt}},
      {"landmarks_mapped"});
  EXPECT_EQ(table,
            "metric            value  bound   result\n"
            "landmarks_mapped  9      -\n"
            "ate_rmse_m        0.12   <= 0.1  FAIL\n"
            "detection_recall  0.9    >= 0.8  pass\n");
}

TEST(FormatSummaryTable, AThresholdOnAnUnknownMetricIsAnError) {
  EXPECT_THROW(FormatSummaryTable({}, {{"ate_rmse_m", std::nullopt, 0.1}}), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness
