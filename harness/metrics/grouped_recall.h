// Detection recall pooled over groups of feature objects: in a generated
// apartment, what each poster shows (a photograph, an artwork, a procedural
// image) and its hard-case tags (dark, low_texture, repetitive, busy), so a
// user tuning recall sees which kinds of object the detector misses.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/metrics/detection_metrics.h"

namespace salsa::harness {

struct GroupRecall {
  int objects = 0;          // objects of the group in per_object
  int frames_eligible = 0;  // summed over them
  int frames_detected = 0;  // summed over them
  double recall = 0.0;      // frames_detected / frames_eligible (NaN when 0)
};

// Pools per_object's frame counts by group: groups_of[object] lists the groups
// an object belongs to (any number, each counted once); an object of
// per_object with no entry in groups_of belongs to none. Groups in name order.
std::map<std::string, GroupRecall> PoolRecall(
    const std::map<int, ObjectRecall>& per_object,
    const std::map<int, std::vector<std::string>>& groups_of);

}  // namespace salsa::harness
