// A generated apartment as a scene folder: scene.xml, assets/*.png, loop.yaml,
// loop_reverse.yaml and generate.json (docs/GENERATE.md). Written beside the
// folder and swapped in whole, so the folder is always the old one or the new.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/overrides.h"
#include "sim/apartment/apartment.h"

namespace salsa::harness {

// "train" (seeds 0-999), "test" (1000-1049) or "none".
std::string ApartmentSet(std::uint64_t seed);

// The options of one apartment from `salsa generate`'s arguments (or a sweep
// spec's `generated:`): InputError naming a bad --rooms, --size-m or --set.
sim::apartment::GenerateOptions MakeGenerateOptions(std::uint64_t seed, int rooms,
                                                    const std::string& size_m,
                                                    const std::filesystem::path& image_root,
                                                    const std::vector<Override>& sets);

// sim::apartment::Generate with its errors as the harness's (exit 2 and 3).
sim::apartment::Apartment GenerateApartment(const sim::apartment::GenerateOptions& options);

// InputError when `dir` is a file, or a folder salsa generate did not write
// (no generate.json, not empty): such a folder is never replaced.
void CheckApartmentOut(const std::filesystem::path& dir);

// Writes the folder (replacing an apartment there). Throws InputError as
// CheckApartmentOut, EnvironmentError when writing fails (nothing is left
// half-written), InterruptedError on Ctrl-C.
void WriteApartmentFolder(const sim::apartment::Apartment& apartment,
                          const std::filesystem::path& dir);

// True when `dir` holds the apartment these options generate (same seed, options
// and generator version): a sweep plan reuses it instead of generating again.
bool ApartmentFolderMatches(const std::filesystem::path& dir,
                            const sim::apartment::GenerateOptions& options);

}  // namespace salsa::harness
