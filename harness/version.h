// The salsa version string (git describe at configure time).
#pragma once

namespace salsa::harness {

const char* Version();

}  // namespace salsa::harness
