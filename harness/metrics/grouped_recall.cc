#include "harness/metrics/grouped_recall.h"

#include <limits>
#include <set>

namespace salsa::harness {

std::map<std::string, GroupRecall> PoolRecall(
    const std::map<int, ObjectRecall>& per_object,
    const std::map<int, std::vector<std::string>>& groups_of) {
  std::map<std::string, GroupRecall> pooled;
  for (const auto& [object, r] : per_object) {
    const auto it = groups_of.find(object);
    if (it == groups_of.end()) continue;
    const std::set<std::string> groups(it->second.begin(), it->second.end());
    for (const std::string& g : groups) {
      GroupRecall& p = pooled[g];
      ++p.objects;
      p.frames_eligible += r.frames_eligible;
      p.frames_detected += r.frames_detected;
    }
  }
  for (auto& [name, p] : pooled) {
    p.recall = p.frames_eligible > 0 ? static_cast<double>(p.frames_detected) / p.frames_eligible
                                     : std::numeric_limits<double>::quiet_NaN();
  }
  return pooled;
}

}  // namespace salsa::harness
