#include "harness/output_dir.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <system_error>
#include <vector>

#include "harness/errors.h"
#include "harness/io/atomic_file.h"
#include "harness/output_lock.h"
#include "harness/output_manifest.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

void CreateFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw EnvironmentError(dir.string() + ": cannot create the output folder (" +
                           (ec ? ec.message() : std::string("a file of that name is in the way")) +
                           ")");
  }
}

}  // namespace

void RefuseOverwritingInput(const fs::path& dir, const std::string& name, const fs::path& input) {
  std::error_code ec;
  const fs::path p = dir / name;
  if (!input.empty() && fs::exists(p, ec) && fs::equivalent(p, input, ec)) {
    throw InputError(input.string() + ": the output " + p.string() +
                     " would overwrite this input file; choose another --out or rename the file");
  }
}

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  CreateFolder(dir_);
}

OutputDir::OutputDir(fs::path dir, OwnedOutputs owned)
    : dir_(std::move(dir)), inputs_(std::move(owned.inputs)) {
  for (const auto& name : owned.names) {
    for (const auto& in : inputs_) RefuseOverwritingInput(dir_, name, in);
  }
  CreateFolder(dir_);
  lock_ = std::make_shared<OutputLock>(dir_);
  RemovePreviousOutputs(dir_, owned.names, inputs_);
  manifest_ = std::make_shared<OutputManifest>(dir_);
}

void OutputDir::Claim(const fs::path& file) const {
  const fs::path rel = file.lexically_relative(dir_).lexically_normal();
  if (rel.empty() || *rel.begin() == "..") {
    throw std::invalid_argument("OutputDir::Claim: " + file.string() + " is not inside " +
                                dir_.string());
  }
  Record(rel.generic_string());
}

void OutputDir::Record(const std::string& name) const {
  for (const auto& in : inputs_) RefuseOverwritingInput(dir_, name, in);
  if (manifest_) manifest_->Add(name);
}

fs::path OutputDir::Prepare(const std::string& name) const {
  Record(name);
  const fs::path p = dir_ / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec)
    throw EnvironmentError(p.parent_path().string() + ": cannot create folder (" + ec.message() +
                           ")");
  return p;
}

void OutputDir::WriteText(const std::string& name, std::string_view contents) const {
  WriteFileAtomically(Prepare(name), contents);
}

void OutputDir::WriteJson(const std::string& name, const nlohmann::ordered_json& json) const {
  WriteText(name, json.dump(2) + "\n");
}

void OutputDir::WriteImage(const std::string& name, const cv::Mat& image) const {
  std::vector<uchar> buf;
  if (!cv::imencode(fs::path(name).extension().string(), image, buf)) {
    throw EnvironmentError((dir_ / name).string() + ": cannot encode the image");
  }
  WriteText(name, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

std::filesystem::path DefaultOutDir(const std::filesystem::path& scenario,
                                    const std::string& command) {
  return std::filesystem::path("runs") / (scenario.stem().string() + "-" + command);
}

}  // namespace salsa::harness
