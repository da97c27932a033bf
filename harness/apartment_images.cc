#include "harness/apartment_images.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/errors.h"

namespace salsa::harness {

std::optional<std::map<std::string, ObjectImage>> ReadObjectImages(
    const std::filesystem::path& generate_json) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(generate_json, ec)) return std::nullopt;
  std::ifstream in(generate_json);
  if (!in) throw EnvironmentError(generate_json.string() + ": cannot be read");
  std::map<std::string, ObjectImage> images;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& ob : j.at("objects")) {
      if (!ob.at("feature").get<bool>()) continue;
      ObjectImage im;
      im.object_kind = ob.at("kind").get<std::string>();
      im.image_kind = "none";
      if (ob.contains("image")) {
        const auto& image = ob.at("image");
        im.image_kind = image.at("kind").get<std::string>();
        std::istringstream tags(image.value("tags", std::string()));
        for (std::string t; tags >> t;) im.tags.push_back(t);
        if (im.tags.empty()) im.tags.push_back("untagged");
      }
      images[ob.at("name").get<std::string>()] = im;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(generate_json.string() + ": not a generate.json of salsa generate (" +
                     e.what() + ")");
  }
  return images;
}

}  // namespace salsa::harness
