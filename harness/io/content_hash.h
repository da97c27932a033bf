// A short, stable content hash for ids and change detection (not for
// security): 64-bit FNV-1a, written as 16 lower-case hex digits. The same
// bytes give the same id on every machine.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace salsa::harness {

std::uint64_t Fnv1a64(std::string_view bytes);

// Fnv1a64 as 16 hex digits, e.g. "cbf29ce484222325" for "".
std::string ContentHash(std::string_view bytes);

// ContentHash of a file's bytes. Throws std::runtime_error naming the file
// when it cannot be read.
std::string FileContentHash(const std::filesystem::path& file);

}  // namespace salsa::harness
