// Writing a file so that a reader never sees it half-written: the contents go
// to a temporary file in the same folder, which is then renamed over the
// target (rename is atomic within one file system). No fsync: this protects
// against a crash of salsa, not of the machine.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string_view>
#include <vector>

namespace salsa::harness {

// Writes `contents` to `path`, replacing any file there. The folder must exist.
// On failure (no such folder, a full disk, a read-only file system) removes
// the temporary file and throws EnvironmentError (harness/errors.h, exit 3)
// naming `path` and the reason.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

// Encodes `image` in the format named by path's extension (cv::imencode:
// ".png", ".pgm", ".jpg", ...; `params` as for cv::imwrite) and writes it
// atomically. Throws std::runtime_error naming `path` when the extension is
// missing or unsupported or encoding fails (a bug of the caller), and
// EnvironmentError as WriteFileAtomically when writing fails.
void WriteImageAtomically(const std::filesystem::path& path, const cv::Mat& image,
                          const std::vector<int>& params = {});

}  // namespace salsa::harness
