// libFuzzer target: the scenario loader with --set overrides. The input is a
// scenario's YAML text; lines after a line "#--set" are overrides, one KEY=VALUE
// per line. Bad input must end in InputError (exit 2); anything else — another
// exception, an assert, a sanitizer report — is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "harness/errors.h"
#include "harness/overrides.h"
#include "harness/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace h = salsa::harness;
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<h::Override> overrides;
  try {
    if (const auto cut = text.find("\n#--set\n"); cut != std::string::npos) {
      std::istringstream sets(text.substr(cut + 8));
      for (std::string line; std::getline(sets, line);) {
        if (!line.empty()) overrides.push_back(h::ParseOverride(line));
      }
      text.resize(cut);
    }
    (void)h::ParseScenario(text, "fuzz.yaml", overrides);
  } catch (const h::InputError&) {
  }
  return 0;
}
