// A run's thresholds as a JUnit XML report, for CI systems that show tests:
//   <testsuites name=S tests=N failures=F>
//     <testsuite name=S tests=N failures=F errors="0">
//       <properties> <property name=METRIC value=V/> (every metric) </properties>
//       <testcase classname=S name=METRIC> [<failure message=M type="threshold">M</failure>]
//     ...
// one testcase per threshold (named by its metric), with a <failure> per
// missed bound. Metrics sorted by name, numbers "%.9g", text XML-escaped; no
// timestamps, so the same run gives the same bytes.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "harness/io/thresholds.h"
#include "sim/xml_escape.h"

namespace salsa::harness {

// The one XML escaper (sim/xml_escape.h), for the harness's writers.
using sim::XmlEscape;

// `failures` is CheckThresholds(metrics, thresholds).
std::string FormatJunitXml(const std::string& scenario,
                           const std::map<std::string, double>& metrics,
                           const std::vector<Threshold>& thresholds,
                           const std::vector<Failure>& failures);

}  // namespace salsa::harness
