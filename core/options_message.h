// The message an options struct's Validate() returns for a broken field.
#pragma once

#include <sstream>
#include <string>

namespace salsa::core {

// "<field> must be <rule> (got <value>)", from "<field> must be <rule>" and the value.
template <typename T>
std::string WithValue(const std::string& field_must_be_rule, const T& value) {
  std::ostringstream s;
  s << field_must_be_rule << " (got " << value << ")";
  return s.str();
}

}  // namespace salsa::core
