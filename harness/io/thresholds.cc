#include "harness/io/thresholds.h"

#include <cassert>
#include <cmath>
#include <stdexcept>

#include "harness/io/number_format.h"

namespace salsa::harness {
namespace {

std::string Num(double v) {
  return FormatNumber(v, 4);
}

Failure MakeFailure(const std::string& metric, double value, double bound, bool is_max) {
  Failure f{.metric = metric, .value = value, .bound = bound, .is_max = is_max, .message = {}};
  if (std::isnan(value)) {
    f.message = metric + " nan (undefined), must be " + (is_max ? "<= " : ">= ") + Num(bound);
  } else {
    f.message = metric + " " + Num(value) + (is_max ? " > " : " < ") + Num(bound);
  }
  return f;
}

}  // namespace

std::optional<std::string> Threshold::Validate() const {
  if (!min && !max) return "needs min or max";
  if (min && max && *min > *max) return "min is greater than max";
  return std::nullopt;
}

std::vector<Failure> CheckThresholds(const std::map<std::string, double>& metrics,
                                     const std::vector<Threshold>& thresholds) {
  std::vector<Failure> failures;
  for (const Threshold& t : thresholds) {
    const auto it = metrics.find(t.metric);
    if (it == metrics.end()) {
      throw std::invalid_argument("threshold on unknown metric '" + t.metric + "'");
    }
    assert(!t.Validate());
    const double v = it->second;
    if (std::isnan(v)) {  // one failure, on the max if there is one
      failures.push_back(t.max ? MakeFailure(t.metric, v, *t.max, true)
                               : MakeFailure(t.metric, v, *t.min, false));
      continue;
    }
    if (t.min && !(v >= *t.min)) failures.push_back(MakeFailure(t.metric, v, *t.min, false));
    if (t.max && !(v <= *t.max)) failures.push_back(MakeFailure(t.metric, v, *t.max, true));
  }
  return failures;
}

std::string DescribeBound(const Threshold& t) {
  if (t.min && t.max) return "in [" + Num(*t.min) + ", " + Num(*t.max) + "]";
  if (t.max) return "<= " + Num(*t.max);
  if (t.min) return ">= " + Num(*t.min);
  return "";
}

}  // namespace salsa::harness
