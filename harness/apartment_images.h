// What the feature objects of a generated apartment show, read back from its
// generate.json (docs/GENERATE.md): for detect-eval's recall by kind of image.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace salsa::harness {

struct ObjectImage {
  std::string object_kind;        // "poster", "fridge", "books"
  std::string image_kind;         // "photograph", "artwork", "procedural", "recipe"; "none"
  std::vector<std::string> tags;  // "dark", "low_texture", "repetitive", "busy"; "untagged"; none
                                  // without an image
};

// Body name -> what it shows, for every feature object of generate_json.
// nullopt when the file does not exist (a scene salsa generate did not write);
// InputError naming the file when it is not a generate.json (a key missing,
// not JSON), EnvironmentError when it cannot be opened.
std::optional<std::map<std::string, ObjectImage>> ReadObjectImages(
    const std::filesystem::path& generate_json);

}  // namespace salsa::harness
