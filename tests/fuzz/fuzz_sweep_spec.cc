// libFuzzer target: the sweep spec parser. The input is a spec's YAML text,
// parsed as scenes/sweeps/fuzz_spec.yaml from the project root, so the shipped specs' scenario
// paths resolve (a missing one is refused). Bad input must end in InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/errors.h"
#include "harness/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace h = salsa::harness;
  try {
    (void)h::ParseSweepSpec(std::string(reinterpret_cast<const char*>(data), size),
                            "scenes/sweeps/fuzz_spec.yaml");
  } catch (const h::InputError&) {
  }
  return 0;
}
