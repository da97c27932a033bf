#include "harness/io/junit_writer.h"

#include <gtest/gtest.h>

namespace salsa::harness {
namespace {

TEST(XmlEscape, ReplacesMarkupCharactersAndForbiddenControls) {
  EXPECT_EQ(XmlEscape("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
  EXPECT_EQ(XmlEscape(std::string("x\x01y\tz", 5)), "x?y\tz");
}

TEST(FormatJunitXml, OneTestcasePerThresholdWithFailuresAndMetricProperties) {
  const std::map<std::string, double> metrics = {{"ate_rmse_m", 0.12}, {"landmarks_mapped", 9}};
  const std::vector<Threshold> thresholds = {{"ate_rmse_m", std::nullopt, 0.10},
                                             {"landmarks_mapped", 5, std::nullopt}};
  const std::string xml =
      FormatJunitXml("loop<1>", metrics, thresholds, CheckThresholds(metrics, thresholds));
  EXPECT_EQ(xml,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"loop&lt;1&gt;\" tests=\"2\" failures=\"1\">\n"
            "  <testsuite name=\"loop&lt;1&gt;\" tests=\"2\" failures=\"1\" errors=\"0\">\n"
            "    <properties>\n"
            "      <property name=\"ate_rmse_m\" value=\"0.12\"/>\n"
            "      <property name=\"landmarks_mapped\" value=\"9\"/>\n"
            "    </properties>\n"
            "    <testcase classname=\"loop&lt;1&gt;\" name=\"ate_rmse_m\">\n"
            "      <failure message=\"ate_rmse_m 0.12 &gt; 0.1\" type=\"threshold\">"
            "ate_rmse_m 0.12 &gt; 0.1</failure>\n"
            "    </testcase>\n"
            "    <testcase classname=\"loop&lt;1&gt;\" name=\"landmarks_mapped\"/>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

TEST(FormatJunitXml, NoThresholdsIsAnEmptyPassingSuite) {
  const std::string xml = FormatJunitXml("s", {{"ate_rmse_m", 0.1}}, {}, {});
  EXPECT_NE(xml.find("tests=\"0\" failures=\"0\""), std::string::npos);
  EXPECT_EQ(xml.find("<testcase"), std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
