#include "harness/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

// A name no other writer (thread or process) uses at the same time.
fs::path TemporaryPathFor(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return tmp;
}

[[noreturn]] void Fail(const fs::path& path, const fs::path& tmp, const std::string& reason) {
  std::error_code ignored;
  fs::remove(tmp, ignored);
  throw EnvironmentError("cannot write " + path.string() + ": " + reason);
}

}  // namespace

void WriteFileAtomically(const fs::path& path, std::string_view contents) {
  const fs::path tmp = TemporaryPathFor(path);
  errno = 0;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) Fail(path, tmp, std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) Fail(path, tmp, errno != 0 ? std::strerror(errno) : "write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) Fail(path, tmp, ec.message());
}

void WriteImageAtomically(const fs::path& path, const cv::Mat& image,
                          const std::vector<int>& params) {
  const std::string ext = path.extension().string();
  if (ext.empty()) {
    throw std::runtime_error("cannot write " + path.string() + ": no image extension");
  }
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, bytes, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.err);
  }
  if (!ok) throw std::runtime_error("cannot write " + path.string() + ": image encoding failed");
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace salsa::harness
