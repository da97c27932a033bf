// The record of what a command wrote into its output folder, so that the next
// command into the same folder removes exactly that and nothing else (README
// "What a reused --out folder holds"). The record is the file
// <folder>/.salsa-outputs, one relative path a line, appended before each file
// is written: a run that is interrupted, or fails half-way, still lists what
// it wrote.
#pragma once

#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace salsa::harness {

inline constexpr const char* kOutputManifest = ".salsa-outputs";

// Removes from `dir` the files its manifest lists, the files named in `names`
// (what this command writes at the top level: removing them first is
// overwriting them early, and covers folders written before the manifest
// existed), any "<listed>.tmp.*" left by a killed writer, the folders so
// emptied, and the manifest. Never removes a file equivalent to one of
// `inputs`, a folder, or anything outside `dir`. A missing `dir` is fine.
// Throws EnvironmentError naming the path that cannot be removed.
void RemovePreviousOutputs(const std::filesystem::path& dir, const std::vector<std::string>& names,
                           const std::vector<std::filesystem::path>& inputs);

// The manifest of the command now writing into `dir` (which must exist).
class OutputManifest {
 public:
  explicit OutputManifest(std::filesystem::path dir);
  // Appends `name` (relative to the folder) once. Thread-safe. Throws
  // EnvironmentError when the manifest cannot be written.
  void Add(const std::string& name);

 private:
  std::filesystem::path file_;
  std::mutex mutex_;
  std::ofstream out_;
  std::set<std::string> names_;
};

}  // namespace salsa::harness
