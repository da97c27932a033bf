// Checks yaml-cpp leaves to its user: a mapping whose key is itself a list or a
// mapping (`? [a, b]`), a key given twice (yaml-cpp keeps both and `node[key]`
// returns the first), quoted scalars read as numbers, and raw bytes echoed in
// messages.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace salsa::harness {

// Walks the whole document: every mapping key is a scalar and appears once.
// Throws InputError "<file>: <dotted.key>: ..." naming the first offender.
void CheckYamlKeys(const YAML::Node& root, const std::filesystem::path& file);

// True for a scalar written in quotes or as a block ("320", '5', |): YAML's
// non-specific tag "!" marks it a string, never a number or a boolean.
bool IsQuotedScalar(const YAML::Node& node);

// `text` fit for a one-line message: control and non-ASCII bytes as \xNN,
// cut to `max_chars` with "..." after.
std::string Printable(const std::string& text, std::size_t max_chars = 60);

}  // namespace salsa::harness
