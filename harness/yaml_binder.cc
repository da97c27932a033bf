#include "harness/yaml_binder.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

#include "harness/errors.h"
#include "harness/yaml_checks.h"

namespace salsa::harness {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "<empty>";
  if (node.IsScalar())
    return (IsQuotedScalar(node) ? "the quoted string '" : "'") + Printable(node.Scalar()) + "'";
  if (node.IsSequence()) return "<a list>";
  return "<a mapping>";
}

void FailValidation(const std::filesystem::path& file, const std::string& section,
                    const std::string& message) {
  throw InputError(file.string() + ": " + (section.empty() ? "" : section + ": ") + message);
}

YamlSection::YamlSection(const YAML::Node& node, std::string dotted_path,
                         std::filesystem::path file)
    : node_(node), path_(std::move(dotted_path)), file_(std::move(file)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    Fail(path_.empty() ? "<top level>" : path_,
         "must be a mapping of keys to values, got " + Describe(node_));
  }
}

std::string YamlSection::Key(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void YamlSection::Fail(const std::string& dotted_key, const std::string& what) const {
  throw InputError(file_.string() + ": " + dotted_key + ": " + what);
}

bool YamlSection::Has(const char* key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

YAML::Node YamlSection::Get(const char* key) {
  bound_.insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node v = node_[key];
  if (v.IsDefined() && v.IsNull()) Fail(Key(key), "has no value");
  return v;
}

namespace {

// A number or a boolean is written plain: "320" in quotes is a string.
template <typename T>
bool Convert(const YAML::Node& n, T* out) {
  if (!n.IsScalar() || IsQuotedScalar(n)) return false;
  try {
    *out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

void YamlSection::Field(const char* key, double* value) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return Note(key, *value);
  double v;
  if (!Convert(n, &v)) Fail(Key(key), "must be a number, got " + Describe(n));
  if (!std::isfinite(v)) Fail(Key(key), "must be a finite number, got " + Describe(n));
  *value = v;
  Note(key, *value);
}

void YamlSection::Field(const char* key, int* value) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return Note(key, *value);
  long long v;
  if (!Convert(n, &v)) Fail(Key(key), "must be an integer, got " + Describe(n));
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    Fail(Key(key), "is out of range, got " + Describe(n));
  }
  *value = static_cast<int>(v);
  Note(key, *value);
}

void YamlSection::Field(const char* key, std::uint64_t* value) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return Note(key, *value);
  if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-') {
    Fail(Key(key), "must be a non-negative integer, got " + Describe(n));
  }
  std::uint64_t v;
  if (!Convert(n, &v)) Fail(Key(key), "must be a non-negative integer, got " + Describe(n));
  *value = v;
  Note(key, *value);
}

void YamlSection::Field(const char* key, bool* value) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return Note(key, *value);
  bool v;
  if (!Convert(n, &v)) Fail(Key(key), "must be true or false, got " + Describe(n));
  *value = v;
  Note(key, *value);
}

void YamlSection::Field(const char* key, std::string* value) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return Note(key, *value);
  if (!n.IsScalar()) Fail(Key(key), "must be a string, got " + Describe(n));
  *value = n.Scalar();
  Note(key, *value);
}

void YamlSection::Section(const char* key, const std::function<void(YamlSection&)>& bind) {
  YAML::Node n = Get(key);
  YamlSection sub(n, Key(key), file_);
  sub.record_ = record_;
  bind(sub);
  sub.Finish();
}

void YamlSection::Record(const char* key, std::string text) {
  if (record_) record_->emplace_back(Key(key), std::move(text));
}

void YamlSection::Note(const char* key, double v) {
  if (record_) Record(key, fmt::format("{:.17g}", v));
}
void YamlSection::Note(const char* key, long long v) {
  if (record_) Record(key, std::to_string(v));
}
void YamlSection::Note(const char* key, std::uint64_t v) {
  if (record_) Record(key, std::to_string(v));
}
void YamlSection::Note(const char* key, bool v) {
  if (record_) Record(key, v ? "true" : "false");
}
void YamlSection::Note(const char* key, const std::string& v) {
  if (record_) Record(key, v);
}

void YamlSection::Custom(
    const char* key,
    const std::function<void(const YAML::Node&, const std::string& dotted_key)>& parse) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return;
  parse(n, Key(key));
}

void YamlSection::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "<key>";
    if (!bound_.count(k)) Fail(path_.empty() ? k : path_ + "." + k, "unknown key");
  }
}

}  // namespace salsa::harness
