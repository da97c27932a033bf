// A sweep's `generated:` apartments: made with `salsa generate` when the sweep
// is planned, into <sweep>/apartments/<seed>/ (an apartment already there with
// the same seed, options and generator version is kept), so workers on a
// cluster read them from the sweep folder like any other scenario.
#pragma once

#include <filesystem>

#include "harness/sweep_spec.h"

namespace salsa::harness {

// Appends each apartment's scenarios (as "apartment_<seed>/loop") to
// spec->scenarios and scenario_names, checked like the spec's own. No-op
// without `generated:`. Prints one progress line per apartment.
void AddGeneratedScenarios(SweepSpec* spec, const std::filesystem::path& sweep_dir);

}  // namespace salsa::harness
