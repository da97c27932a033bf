#include "harness/io/read_file.h"

#include <fstream>

namespace salsa::harness {

std::optional<std::string> ReadFileBytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  const auto size = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  if (!in || ec) return std::nullopt;
  std::string out(size, '\0');
  if (!in.read(out.data(), static_cast<std::streamsize>(size))) return std::nullopt;
  return out;
}

}  // namespace salsa::harness
