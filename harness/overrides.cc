#include "harness/overrides.h"

#include <sstream>

#include "harness/errors.h"

namespace salsa::harness {

Override ParseOverride(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + argument +
                     ": expected key=value (a dotted key such as camera.width_px=320)");
  }
  Override o{argument.substr(0, eq), argument.substr(eq + 1)};
  std::stringstream ss(o.dotted_key);
  std::string seg;
  while (std::getline(ss, seg, '.')) {
    if (seg.empty())
      throw InputError("--set " + argument + ": empty segment in key '" + o.dotted_key + "'");
  }
  if (o.dotted_key.back() == '.') throw InputError("--set " + argument + ": key ends with '.'");
  return o;
}

void ApplyOverrides(YAML::Node& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    std::vector<std::string> segs;
    std::stringstream ss(o.dotted_key);
    for (std::string s; std::getline(ss, s, '.');) segs.push_back(s);
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw InputError("--set " + o.dotted_key + "=" + o.value + ": not a YAML value (" + e.msg +
                       ")");
    }
    YAML::Node node = root;
    std::string walked;
    for (size_t i = 0; i + 1 < segs.size(); ++i) {
      walked += (i ? "." : "") + segs[i];
      YAML::Node next = node[segs[i]];
      if (!next.IsDefined() || next.IsNull()) {
        node[segs[i]] = YAML::Node(YAML::NodeType::Map);
        next.reset(node[segs[i]]);
      } else if (!next.IsMap()) {
        throw InputError("--set " + o.dotted_key + "=" + o.value + ": " + walked +
                         " is not a mapping, so it has no key '" + segs[i + 1] + "'");
      }
      node.reset(next);
    }
    node[segs.back()] = value;
  }
}

}  // namespace salsa::harness
