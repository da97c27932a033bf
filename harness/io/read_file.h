// Reading a whole file into memory: the one helper every reader uses.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace salsa::harness {

// The file's bytes, or nullopt when it cannot be opened or read whole.
std::optional<std::string> ReadFileBytes(const std::filesystem::path& file);

}  // namespace salsa::harness
