#include "harness/io/image_header.h"

#include <algorithm>
#include <string>

namespace salsa::harness {

namespace {

std::uint32_t BigEndian(const std::vector<uchar>& b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | b[at + i];
  return v;
}

}  // namespace

// The size a PNG's IHDR or a JPEG's SOF marker claims; nullopt for other formats.
std::optional<ImageHeaderSize> ImageSizeFromHeader(const std::vector<uchar>& b) {
  static const uchar kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 24 && std::equal(kPng, kPng + 8, b.begin()) &&
      std::string(b.begin() + 12, b.begin() + 16) == "IHDR") {
    return ImageHeaderSize{BigEndian(b, 16, 4), BigEndian(b, 20, 4)};
  }
  if (b.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    for (std::size_t i = 2; i + 9 < b.size();) {
      if (b[i] != 0xFF) return std::nullopt;
      const uchar marker = b[i + 1];
      if (marker == 0xFF) {  // fill byte
        ++i;
        continue;
      }
      const bool sof =
          marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (sof) return ImageHeaderSize{BigEndian(b, i + 7, 2), BigEndian(b, i + 5, 2)};
      if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
        i += 2;
        continue;
      }
      i += 2 + BigEndian(b, i + 2, 2);
    }
  }
  return std::nullopt;
}

}  // namespace salsa::harness
