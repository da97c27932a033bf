#include "harness/io/summary_table.h"

#include <algorithm>
#include <array>
#include <set>

#include "harness/io/number_format.h"

namespace salsa::harness {

std::string FormatSummaryTable(const std::map<std::string, double>& metrics,
                               const std::vector<Threshold>& thresholds,
                               const std::vector<std::string>& order) {
  const std::vector<Failure> failures = CheckThresholds(metrics, thresholds);
  std::set<std::string> failed;
  for (const Failure& f : failures) failed.insert(f.metric);

  std::vector<std::string> names;
  std::set<std::string> listed;
  for (const std::string& n : order) {
    if (metrics.count(n) && listed.insert(n).second) names.push_back(n);
  }
  for (const auto& [n, v] : metrics) {
    if (listed.insert(n).second) names.push_back(n);
  }

  using Row = std::array<std::string, 4>;
  std::vector<Row> rows = {{"metric", "value", "bound", "result"}};
  for (const std::string& n : names) {
    std::string bound, result;
    for (const Threshold& t : thresholds) {
      if (t.metric != n) continue;
      bound += (bound.empty() ? "" : ", ") + DescribeBound(t);
      result = failed.count(n) ? "FAIL" : "pass";
    }
    rows.push_back({n, FormatNumber(metrics.at(n), 6), bound.empty() ? "-" : bound, result});
  }
  std::array<size_t, 4> width{};
  for (const Row& r : rows) {
    for (size_t c = 0; c < 4; ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string out;
  for (const Row& r : rows) {
    std::string line;
    for (size_t c = 0; c < 4; ++c) {
      line += r[c];
      if (c + 1 < 4) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace salsa::harness
