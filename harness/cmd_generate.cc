// `salsa generate --seed N --out DIR`: a procedural apartment (sim/apartment/)
// written as a self-contained scene folder: scene.xml, assets/*.png,
// loop.yaml, loop_reverse.yaml and generate.json. The folder is written beside
// DIR and swapped in whole, so DIR is always either the old folder or the new.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "harness/apartment_folder.h"
#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "sim/apartment/apartment.h"
#include "sim/apartment/generate_options.h"

namespace salsa::harness {

namespace ap = sim::apartment;
namespace fs = std::filesystem;

int RunGenerate(const GenerateArgs& args) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const ap::GenerateOptions o =
      MakeGenerateOptions(args.seed, args.rooms, args.size_m, args.image_root, args.sets);
  if (args.out_dir.empty()) throw InputError("--out: give the folder to write the apartment into");
  const fs::path dir = fs::absolute(args.out_dir).lexically_normal();
  CheckApartmentOut(dir);
  const ap::Apartment a = GenerateApartment(o);
  ThrowIfInterrupted();

  WriteApartmentFolder(a, dir);
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  int features = 0;
  for (const auto& ob : a.objects) features += ob.feature;
  std::printf(
      "salsa generate: seed %llu (%s set, draw %d): %zu rooms, %.2f x %.2f m, %d feature objects, "
      "%zu objects in all, loop %.1f m; wrote %s in %.2f s\n",
      static_cast<unsigned long long>(o.seed), ApartmentSet(o.seed).c_str(), a.attempt,
      a.layout.rooms.size(), a.layout.width_m, a.layout.height_m, features, a.objects.size(),
      a.path_length_m, dir.c_str(), s);
  return kExitPassed;
}

std::string GenerateOptionsHelp() {
  std::string s = "Options for --set KEY=VALUE (defaults in brackets):";
  std::size_t width = 0;
  for (const auto& i : ap::GenerateOptionTable()) width = std::max(width, i.key.size());
  for (const auto& i : ap::GenerateOptionTable()) {
    s += "\n  " + i.key + std::string(width + 2 - i.key.size(), ' ') + "[" + i.default_text + "] " +
         i.meaning;
  }
  s += "\nSets: train = seeds 0-999 (tune on these), test = seeds 1000-1049 (report on these).\n"
       "Exit codes: 0 written, 2 bad option (nothing written), 3 an image package is missing or "
       "DIR unwritable.";
  return s;
}

}  // namespace salsa::harness
