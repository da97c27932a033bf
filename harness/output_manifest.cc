#include "harness/output_manifest.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

// A manifest line is trusted only as a plain relative path inside the folder.
bool SafeRelative(const std::string& line) {
  if (line.empty() || line[0] == '#') return false;
  const fs::path p(line);
  if (p.is_absolute() || p.has_root_name()) return false;
  for (const auto& part : p) {
    if (part == ".." || part == ".") return false;
  }
  return true;
}

bool IsInput(const fs::path& p, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs) {
    if (fs::equivalent(p, in, ec)) return true;
  }
  return false;
}

void Remove(const fs::path& p) {
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (ec || st.type() == fs::file_type::not_found || st.type() == fs::file_type::directory) return;
  if (!fs::remove(p, ec) && ec) {
    throw EnvironmentError(p.string() + ": cannot remove the previous run's file (" + ec.message() +
                           ")");
  }
}

}  // namespace

void RemovePreviousOutputs(const fs::path& dir, const std::vector<std::string>& names,
                           const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::set<std::string> listed(names.begin(), names.end());
  {
    std::ifstream in(dir / kOutputManifest);
    for (std::string line; std::getline(in, line);) {
      if (SafeRelative(line)) listed.insert(line);
    }
  }
  std::set<fs::path> folders;  // each listed file's folders, inside dir
  for (const auto& name : listed) {
    const fs::path p = dir / name;
    if (!IsInput(p, inputs)) Remove(p);
    for (fs::path f = fs::path(name).parent_path(); !f.empty(); f = f.parent_path())
      folders.insert(f);
  }
  // Temporary files a killed writer left beside the files it was writing.
  folders.insert(fs::path());
  for (const auto& f : folders) {
    for (fs::directory_iterator it(dir / f, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      const std::size_t tmp = file.find(".tmp.");
      if (tmp != std::string::npos && listed.count((f / file.substr(0, tmp)).string()))
        Remove(it->path());
    }
  }
  // The emptied folders, deepest first (a folder holding anything else stays).
  std::vector<fs::path> deepest(folders.begin(), folders.end());
  std::sort(deepest.begin(), deepest.end(), [](const fs::path& a, const fs::path& b) {
    return a.string().size() > b.string().size();
  });
  for (const auto& f : deepest) {
    if (!f.empty() && fs::is_empty(dir / f, ec) && !ec) fs::remove(dir / f, ec);
  }
  Remove(dir / kOutputManifest);
}

OutputManifest::OutputManifest(fs::path dir) : file_(std::move(dir) / kOutputManifest) {
  out_.open(file_, std::ios::trunc);
  out_ << "# salsa: the files the last command into this folder wrote; the next one removes them\n";
  out_.flush();
  if (!out_) throw EnvironmentError("cannot write " + file_.string() + ": " + std::strerror(errno));
}

void OutputManifest::Add(const std::string& name) {
  const std::lock_guard lock(mutex_);
  if (!names_.insert(name).second) return;
  out_ << name << '\n';
  out_.flush();
  if (!out_) throw EnvironmentError("cannot write " + file_.string() + ": " + std::strerror(errno));
}

}  // namespace salsa::harness
