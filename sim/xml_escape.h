// XmlEscape: text made safe inside an XML attribute value or element: the
// five markup characters as entities, and the control characters XML 1.0
// forbids (all below 0x20 but tab, newline and carriage return) as '?'. One
// escaper for every XML salsa writes: the MJCF wrapper of a scene
// (sim/world.cc), junit.xml, the HTML pages.
#pragma once

#include <string>
#include <string_view>

namespace salsa::sim {

inline std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') {
          out += '?';
        } else {
          out += ch;
        }
    }
  }
  return out;
}

}  // namespace salsa::sim
