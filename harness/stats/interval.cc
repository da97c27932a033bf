#include "harness/stats/interval.h"

#include <stdexcept>
#include <string>

namespace salsa::harness::stats {

void RequireConfidence(double confidence, const char* function) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument(std::string(function) + ": confidence must lie in (0, 1), got " +
                                std::to_string(confidence));
  }
}

}  // namespace salsa::harness::stats
