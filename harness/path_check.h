// Checks a scenario's path against the loaded world: the start and every
// waypoint must be clear of obstacles by the robot's radius, and no segment may
// pass through anything (checked at laser height, robot excluded).
#pragma once

#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

// Throws InputError naming the scenario file, the waypoint (path[i]) and what
// blocks it.
void ValidatePathInWorld(const Scenario& scenario, const sim::World& world);

}  // namespace salsa::harness
