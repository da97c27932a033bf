#include "harness/yaml_checks.h"

#include <cstdio>
#include <set>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

void Walk(const YAML::Node& node, const std::string& path, const std::filesystem::path& file) {
  auto where = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      Walk(node[i], path + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      throw InputError(file.string() + ": " + where("<key>") +
                       ": a key must be a plain name, not a list or a mapping (line " +
                       std::to_string(kv.first.Mark().line + 1) + ")");
    }
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      throw InputError(file.string() + ": " + where(Printable(key)) + ": given twice (line " +
                       std::to_string(kv.first.Mark().line + 1) + "); give each key once");
    }
    Walk(kv.second, where(Printable(key)), file);
  }
}

}  // namespace

void CheckYamlKeys(const YAML::Node& root, const std::filesystem::path& file) {
  Walk(root, "", file);
}

bool IsQuotedScalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() == "!";
}

std::string Printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_chars) return out + "...";
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace salsa::harness
