#include "harness/output_dir.h"

#include <opencv2/imgcodecs.hpp>

#include <system_error>
#include <vector>

#include "harness/errors.h"
#include "harness/io/atomic_file.h"

namespace salsa::harness {

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw EnvironmentError(dir_.string() + ": cannot create the output folder (" + ec.message() + ")");
  }
}

std::filesystem::path OutputDir::Prepare(const std::string& name) const {
  const std::filesystem::path p = dir_ / name;
  std::error_code ec;
  std::filesystem::create_directories(p.parent_path(), ec);
  if (ec) throw EnvironmentError(p.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  return p;
}

void OutputDir::WriteText(const std::string& name, std::string_view contents) const {
  const auto p = Prepare(name);
  try {
    WriteFileAtomically(p, contents);
  } catch (const std::exception& e) {
    throw EnvironmentError(e.what());
  }
}

void OutputDir::WriteJson(const std::string& name, const nlohmann::ordered_json& json) const {
  WriteText(name, json.dump(2) + "\n");
}

void OutputDir::WriteImage(const std::string& name, const cv::Mat& image) const {
  const auto p = Prepare(name);
  std::vector<uchar> buf;
  if (!cv::imencode(p.extension().string(), image, buf)) {
    throw EnvironmentError(p.string() + ": cannot encode the image");
  }
  WriteText(name, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

std::filesystem::path DefaultOutDir(const std::filesystem::path& scenario, const std::string& command) {
  return std::filesystem::path("runs") / (scenario.stem().string() + "-" + command);
}

}  // namespace salsa::harness
