// OutputDir: the folder a command writes into. Created when missing, reused when
// it exists; every file is written atomically (a temp file, then a rename), so
// an interrupted command never leaves a half-written file.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace salsa::harness {

class OutputDir {
 public:
  // Creates the folder (and parents). Throws EnvironmentError when it cannot.
  explicit OutputDir(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

  // `name` may contain sub-folders ("left/000001.png"); they are created.
  void WriteText(const std::string& name, std::string_view contents) const;
  void WriteJson(const std::string& name, const nlohmann::ordered_json& json) const;
  // Encoded by extension (.png, .pgm); throws EnvironmentError on failure.
  void WriteImage(const std::string& name, const cv::Mat& image) const;

 private:
  std::filesystem::path Prepare(const std::string& name) const;
  std::filesystem::path dir_;
};

// The default output folder of a command: runs/<scenario name>-<command>.
std::filesystem::path DefaultOutDir(const std::filesystem::path& scenario, const std::string& command);

}  // namespace salsa::harness
