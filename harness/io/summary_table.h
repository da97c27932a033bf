// The table `salsa run` prints at the end: every metric, its bound if the
// scenario has one, and whether it passed. Returns text; the caller prints.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/io/thresholds.h"

namespace salsa::harness {

// One line per metric, in `order` first (typically KnownMetricNames()), then
// the rest by name; columns "metric", "value" ("%.6g"), "bound"
// (DescribeBound, "-" if none), "result" ("pass", "FAIL", "" if no bound),
// left-aligned and padded to the widest entry. Throws what CheckThresholds
// throws.
std::string FormatSummaryTable(const std::map<std::string, double>& metrics,
                               const std::vector<Threshold>& thresholds,
                               const std::vector<std::string>& order = {});

}  // namespace salsa::harness
