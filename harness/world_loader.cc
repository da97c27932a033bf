#include "harness/world_loader.h"

#include <cstdio>

#include "harness/errors.h"
#include "harness/fault_injector.h"
#include "harness/path_check.h"
#include "harness/sensor_loop.h"

namespace salsa::harness {

namespace {

sim::World Load(const Scenario& sc, bool check_path, bool scored, bool render) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(sc.scene_path, ec)) {
    // The path as tried, absolute: a scenario copied elsewhere keeps its
    // relative `scene:`, which then points beside the copy.
    const std::filesystem::path tried = std::filesystem::absolute(sc.scene_path, ec);
    throw InputError(sc.file.string() + ": scene: no such scene file " +
                     (ec ? sc.scene_path : tried).string() +
                     " (`scene:` is relative to the scenario file; a copied scenario must point "
                     "at its scene, e.g. with an absolute path)");
  }
  sim::World world = [&] {
    try {
      return sim::World::Load(sc.scene_path, {sc.camera, sc.laser, render});
    } catch (const InputError& e) {  // the scene's errors, prefixed with the scenario naming it
      throw InputError(sc.file.string() + ": " + e.what());
    }
  }();
  {
    if (scored)
      ValidateSceneForRun(sc, world);  // its errors first, not after the warnings they explain
    for (const auto& w : world.warnings()) std::fprintf(stderr, "salsa: warning: %s\n", w.c_str());
    if (check_path) {
      ValidatePathInWorld(sc, world);
      // A drive beyond the tick limit, or a fault that cannot act, is refused
      // before anything is written.
      const std::int64_t ticks = SensorLoop::CountTicks(sc);
      ValidateFaultsInWorld(sc, world, static_cast<double>(ticks - 1) / sc.drive.tick_hz);
    }
  }
  return world;
}

}  // namespace

sim::World LoadWorld(const Scenario& sc, bool check_path) {
  return Load(sc, check_path, false, true);
}

sim::World LoadScoredWorld(const Scenario& sc, bool render) {
  return Load(sc, true, true, render);
}

}  // namespace salsa::harness
