// The pixel size an encoded image claims in its header, read before decoding
// it, so an oversized image is refused before anything is allocated for it.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace salsa::harness {

struct ImageHeaderSize {
  std::int64_t width = 0, height = 0;
};

// The size a PNG's IHDR or a JPEG's SOF marker claims; nullopt for other
// formats or a header too short to say.
std::optional<ImageHeaderSize> ImageSizeFromHeader(const std::vector<uchar>& bytes);

}  // namespace salsa::harness
