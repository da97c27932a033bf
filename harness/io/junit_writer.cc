#include "harness/io/junit_writer.h"

#include "harness/io/number_format.h"

namespace salsa::harness {

std::string FormatJunitXml(const std::string& scenario,
                           const std::map<std::string, double>& metrics,
                           const std::vector<Threshold>& thresholds,
                           const std::vector<Failure>& failures) {
  const std::string name = XmlEscape(scenario);
  int failed_cases = 0;
  for (const Threshold& t : thresholds) {
    for (const Failure& f : failures) {
      if (f.metric == t.metric) {
        ++failed_cases;
        break;
      }
    }
  }
  const std::string counts = " tests=\"" + std::to_string(thresholds.size()) + "\" failures=\"" +
                             std::to_string(failed_cases) + "\"";
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"" + name + "\"" + counts + ">\n";
  out += "  <testsuite name=\"" + name + "\"" + counts + " errors=\"0\">\n";
  out += "    <properties>\n";
  for (const auto& [metric, value] : metrics) {
    out += "      <property name=\"" + XmlEscape(metric) + "\" value=\"" + FormatNumber(value) +
           "\"/>\n";
  }
  out += "    </properties>\n";
  for (const Threshold& t : thresholds) {
    out += "    <testcase classname=\"" + name + "\" name=\"" + XmlEscape(t.metric) + "\"";
    std::string body;
    for (const Failure& f : failures) {
      if (f.metric != t.metric) continue;
      const std::string m = XmlEscape(f.message);
      body += "      <failure message=\"" + m + "\" type=\"threshold\">" + m + "</failure>\n";
    }
    out += body.empty() ? "/>\n" : ">\n" + body + "    </testcase>\n";
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace salsa::harness
