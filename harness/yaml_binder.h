// YamlSection: strict binding of one YAML mapping onto plain struct fields.
// Every key must be bound (unknown keys are an error), every value must have
// the bound field's type; errors name the file, the dotted key and the value.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace salsa::harness {

class YamlSection {
 public:
  // `node` may be undefined/null (the section is absent: every field keeps its default).
  YamlSection(const YAML::Node& node, std::string dotted_path, std::filesystem::path file);

  void Field(const char* key, double* value);
  void Field(const char* key, int* value);
  void Field(const char* key, bool* value);
  void Field(const char* key, std::uint64_t* value);
  void Field(const char* key, std::string* value);
  // A nested mapping, bound by `bind`.
  void Section(const char* key, const std::function<void(YamlSection&)>& bind);
  // A custom value: `parse` gets the node and the dotted key when present.
  void Custom(const char* key,
              const std::function<void(const YAML::Node&, const std::string& dotted_key)>& parse);
  bool Has(const char* key) const;

  // Record mode: every Field bound from now on (in nested sections too)
  // appends ("dotted.key", its value after binding as text, doubles to 17
  // digits) to `record`, present in the YAML or not. Bound over an empty node,
  // a section's binder then lists exactly what its options hold (the front-end
  // cache's key, frontend_cache_key.h). Custom fields call Record themselves.
  using FieldRecord = std::vector<std::pair<std::string, std::string>>;
  void RecordInto(FieldRecord* record) { record_ = record; }
  bool recording() const { return record_ != nullptr; }
  void Record(const char* key, std::string text);

  // Call after binding every field: an unbound key is an error.
  void Finish() const;

  // An InputError whose message names the file, the key and the value.
  [[noreturn]] void Fail(const std::string& dotted_key, const std::string& what) const;
  const std::filesystem::path& file() const { return file_; }
  std::string Key(const char* key) const;  // dotted path of a key in this section

 private:
  YAML::Node Get(const char* key);
  // Record mode's entry for a bound field (nothing when not recording).
  void Note(const char* key, double v);
  void Note(const char* key, int v) { Note(key, static_cast<long long>(v)); }
  void Note(const char* key, long long v);
  void Note(const char* key, std::uint64_t v);
  void Note(const char* key, bool v);
  void Note(const char* key, const std::string& v);

  YAML::Node node_;
  std::string path_;
  std::filesystem::path file_;
  std::set<std::string> bound_;
  FieldRecord* record_ = nullptr;
};

// The text of a scalar node, for messages ("<mapping>" / "<sequence>" otherwise).
std::string Describe(const YAML::Node& node);

// Reports a failed option validation (a message from Validate()) as an InputError
// naming the file and the section.
[[noreturn]] void FailValidation(const std::filesystem::path& file, const std::string& section,
                                 const std::string& message);

}  // namespace salsa::harness
