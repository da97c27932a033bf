#include "harness/io/content_hash.h"

#include "harness/io/read_file.h"

#include <cstdio>
#include <stdexcept>

namespace salsa::harness {

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string ContentHash(std::string_view bytes) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a64(bytes)));
  return hex;
}

std::string FileContentHash(const std::filesystem::path& file) {
  const std::optional<std::string> bytes = ReadFileBytes(file);
  if (!bytes) throw std::runtime_error(file.string() + ": cannot read it to hash it");
  return ContentHash(*bytes);
}

}  // namespace salsa::harness
