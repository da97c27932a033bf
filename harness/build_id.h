// What identifies this salsa build's code: the executable's GNU build ID (a
// hash the linker writes of the code it linked, salsa's static libraries
// included), so two builds of different code never share a front-end cache
// entry even under one `git describe` version (edits after configure).
#pragma once

#include <string>

namespace salsa::harness {

// The build ID as hex ("868d3a60..."); without one (a linker that writes
// none), the content hash of /proc/self/exe. Computed once.
const std::string& ExecutableBuildId();

}  // namespace salsa::harness
