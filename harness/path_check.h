// Checks a scenario's path against the loaded world: the start and every
// waypoint must be clear of obstacles by the robot's radius, and no segment may
// pass through anything (checked at laser height, robot excluded).
#pragma once

#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

// Throws InputError naming the scenario file, the waypoint (path[i]) and what
// blocks it. Before the path: the scene must have geometry at laser height
// (walls, for the laser and the grids), the truth grid at grid.cell_m must fit
// sim::kMaxTruthGridCells, and the start and every waypoint must lie inside
// the walls' extent.
void ValidatePathInWorld(const Scenario& scenario, const sim::World& world);

// What a scored run needs of the scene beyond the path: a floor, at least one
// feature_ body, and every feature inside the walls' extent. InputError naming
// the scene and the body. (`render` only warns: it is for looking at scenes.)
void ValidateSceneForRun(const Scenario& scenario, const sim::World& world);

// A single pose (`render --at`): inside the walls' extent and clear of every
// obstacle by the robot's radius. `what` names it in the message ("--at").
void ValidatePoseInWorld(const Scenario& scenario, const sim::World& world, const sim::Pose2D& pose,
                         const std::string& what);

}  // namespace salsa::harness
