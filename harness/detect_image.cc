#include "harness/detect_image.h"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "harness/errors.h"
#include "harness/io/image_header.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

using Size = ImageHeaderSize;

void CheckSize(const fs::path& file, Size s) {
  if (s.width * s.height > kDetectMaxPixels) {
    throw InputError(
        fmt::format("{}: {}x{} pixels is over salsa detect's limit of {} pixels (4096x4096)",
                    file.string(), s.width, s.height, kDetectMaxPixels));
  }
  if (s.width < kDetectMinSide || s.height < kDetectMinSide) {
    throw InputError(fmt::format("{}: {}x{} pixels is too small for the detector (at least {}x{})",
                                 file.string(), s.width, s.height, kDetectMinSide, kDetectMinSide));
  }
}

// Decoders report corrupt data on stderr themselves (libpng: "libpng error:
// ..."); salsa's one-line message says it instead.
class QuietStderr {
 public:
  QuietStderr() : level_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
    cv::utils::logging::setLogLevel(level_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  cv::utils::logging::LogLevel level_;
  int saved_ = -1;
};

const char* DepthName(int depth) {
  switch (depth) {
    case CV_8U:
      return "8-bit";
    case CV_8S:
      return "8-bit signed";
    case CV_16U:
      return "16-bit";
    case CV_16S:
      return "16-bit signed";
    case CV_32S:
      return "32-bit integer";
    case CV_32F:
      return "32-bit float";
    case CV_64F:
      return "64-bit float";
    default:
      return "16-bit float";
  }
}

}  // namespace

cv::Mat LoadDetectImage(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such image file");
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read (" + ec.message() + ")");
  if (bytes > kDetectMaxFileBytes) {
    throw InputError(
        fmt::format("{}: {} bytes is over salsa detect's limit of {} MiB for an image file",
                    file.string(), bytes, kDetectMaxFileBytes >> 20));
  }
  std::vector<uchar> data(bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(bytes))) {
    throw InputError(file.string() + ": cannot read the file");
  }
  if (const auto s = ImageSizeFromHeader(data)) CheckSize(file, *s);
  cv::Mat image;
  try {
    const QuietStderr quiet;
    image = cv::imdecode(data, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty())
    throw InputError(file.string() + ": not a decodable image (PNG, JPEG, ...), or truncated");
  CheckSize(file, {image.cols, image.rows});
  if (image.depth() == CV_16U) {
    image.convertTo(image, CV_8U, 1.0 / 257.0);
  } else if (image.depth() != CV_8U) {
    throw InputError(fmt::format("{}: a {} image; the detector takes 8-bit or 16-bit images",
                                 file.string(), DepthName(image.depth())));
  }
  cv::Mat bgr;
  switch (image.channels()) {
    case 1:
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
      break;
    case 2: {  // grey and alpha
      cv::Mat grey;
      cv::extractChannel(image, grey, 0);
      cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
      break;
    }
    case 3:
      bgr = image;
      break;
    case 4:
      cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
      break;
    default:
      throw InputError(
          fmt::format("{}: an image with {} channels; the detector takes grey, grey and alpha, "
                      "BGR or BGRA",
                      file.string(), image.channels()));
  }
  return bgr;
}

}  // namespace salsa::harness
