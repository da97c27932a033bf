// The image `salsa detect IMAGE` reads, checked and converted for the
// detector: any decodable image up to kDetectMaxPixels (4096 x 4096), grey,
// grey + alpha, BGR or BGRA, 8 or 16 bits a channel, becomes 8-bit BGR (16-bit
// values scaled by 1/257, alpha dropped). The size of a PNG or JPEG is read
// from its header, so an oversized one is refused before it is decoded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>

namespace salsa::harness {

inline constexpr std::int64_t kDetectMaxPixels = 4096LL * 4096;  // 16.8 Mpx
inline constexpr int kDetectMinSide = 16;                        // pixels, each side
inline constexpr std::uintmax_t kDetectMaxFileBytes = 256ULL << 20;

// Throws InputError naming the file (and its size, the limit, its bit depth)
// when it is missing, not a decodable image, too large or too small, or of a
// kind the detector cannot take. Decoder messages (libpng's) are not printed.
cv::Mat LoadDetectImage(const std::filesystem::path& file);

}  // namespace salsa::harness
