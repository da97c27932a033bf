#include "harness/sweep_generated.h"

#include <cstdio>

#include "harness/apartment_folder.h"
#include "harness/interrupt.h"

namespace salsa::harness {

void AddGeneratedScenarios(SweepSpec* spec, const std::filesystem::path& sweep_dir) {
  if (!spec->generated) return;
  const SweepGenerated& g = *spec->generated;
  const std::size_t n = g.seeds.size();
  for (std::size_t i = 0; i < n; ++i) {
    ThrowIfInterrupted();
    const std::uint64_t seed = g.seeds[i];
    const auto options = MakeGenerateOptions(seed, g.rooms, "", {}, g.options);
    const std::filesystem::path dir =
        std::filesystem::absolute(sweep_dir / "apartments" / std::to_string(seed))
            .lexically_normal();
    const bool reuse = ApartmentFolderMatches(dir, options);
    if (!reuse) WriteApartmentFolder(GenerateApartment(options), dir);
    std::printf("sweep plan: apartment %zu/%zu (seed %llu, %s set) %s\n", i + 1, n,
                static_cast<unsigned long long>(seed), g.set.c_str(), reuse ? "kept" : "generated");
    std::fflush(stdout);
    for (const std::string& name : g.scenarios) {
      const std::filesystem::path sc = dir / (name + ".yaml");
      ValidateSpecScenario(*spec, sc);
      spec->scenarios.push_back(sc);
      spec->scenario_names.push_back("apartment_" + std::to_string(seed) + "/" + name);
    }
  }
}

}  // namespace salsa::harness
