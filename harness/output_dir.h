// OutputDir: the folder a command writes into. Created when missing, reused when
// it exists; every file is written atomically (a temp file, then a rename), so
// an interrupted command never leaves a half-written file.
//
// A command's own folder (run, record, render, detect, detect-eval: the
// constructor with OwnedOutputs) holds that command's outputs only: first the
// previous command's outputs are removed (output_manifest.h), files salsa did
// not write are kept, and no output may replace one of the command's inputs.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

class OutputManifest;
class OutputLock;

struct OwnedOutputs {
  // The files the command reads (scenario, scene, image): never overwritten nor removed.
  std::vector<std::filesystem::path> inputs;
  // The top-level names it writes, checked against `inputs` before anything is
  // touched, and removed with the previous outputs.
  std::vector<std::string> names;
};

class OutputDir {
 public:
  // Creates the folder (and parents). Throws EnvironmentError when it cannot.
  // Files already there stay (sweep folders, which several commands share).
  explicit OutputDir(std::filesystem::path dir);
  // A command's own folder: throws InputError naming the file when one of
  // `owned.names` in `dir` is one of `owned.inputs`; then takes the folder's
  // lock (EnvironmentError when another command holds it, output_lock.h),
  // removes the previous command's outputs and records this one's
  // (output_manifest.h).
  OutputDir(std::filesystem::path dir, OwnedOutputs owned);

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

  // `name` may contain sub-folders ("left/000001.png"); they are created.
  void WriteText(const std::string& name, std::string_view contents) const;
  void WriteJson(const std::string& name, const nlohmann::ordered_json& json) const;
  // Encoded by extension (.png, .pgm); throws EnvironmentError on failure.
  void WriteImage(const std::string& name, const cv::Mat& image) const;
  // Records a file that other code writes at `file`, a path made from path()
  // (out.path() / "index.html"): throws InputError when it is one of the
  // inputs, std::invalid_argument when it is not inside the folder.
  void Claim(const std::filesystem::path& file) const;

 private:
  void Record(const std::string& name) const;  // `name` relative to the folder
  std::filesystem::path Prepare(const std::string& name) const;
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> inputs_;
  std::shared_ptr<OutputLock> lock_;          // null: a shared folder, not locked
  std::shared_ptr<OutputManifest> manifest_;  // null: a shared folder, nothing recorded
};

// Throws InputError when `dir`/`name` exists and is the file `input`
// (the same file by any path), naming both.
void RefuseOverwritingInput(const std::filesystem::path& dir, const std::string& name,
                            const std::filesystem::path& input);

// The default output folder of a command: runs/<scenario name>-<command>.
std::filesystem::path DefaultOutDir(const std::filesystem::path& scenario,
                                    const std::string& command);

}  // namespace salsa::harness
