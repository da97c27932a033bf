// LoadWorld: the scenario's world with the robot added, its path checked, and
// the simulator's warnings passed to stderr. Maps the simulator's errors to the
// harness's (InputError: exit 2, EnvironmentError: exit 3).
#pragma once

#include "harness/scenario.h"
#include "sim/world.h"

namespace salsa::harness {

sim::World LoadWorld(const Scenario& scenario, bool check_path = true);

// LoadWorld for the commands that score against truth (run, record,
// detect-eval): the scene must also pass ValidateSceneForRun (a floor, feature_
// bodies, all inside the walls). `render` false: no EGL context (a run served
// by the front-end cache renders nothing; sim::WorldOptions::render).
sim::World LoadScoredWorld(const Scenario& scenario, bool render = true);

}  // namespace salsa::harness
