// Provenance of a run for its reports: salsa's version, the renderer that made
// the images, the scenario seed and the seed of every noise stream.
#pragma once

#include <nlohmann/json.hpp>

#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "sim/egl_context.h"

namespace salsa::harness {

nlohmann::ordered_json RendererJson(const sim::RendererInfo& info);
nlohmann::ordered_json SeedsJson(std::uint64_t scenario_seed, const StreamSeeds& seeds);
// The scenario's faults, one line each: "faults[0] (kidnap at 14 s)".
nlohmann::ordered_json FaultsJson(const std::vector<Fault>& faults);
// {version, renderer, seed, seed_streams}; with faults, their two streams'
// seeds in seed_streams and `faults` (FaultsJson).
nlohmann::ordered_json ProvenanceJson(const Scenario& scenario, const sim::RendererInfo& info);

}  // namespace salsa::harness
