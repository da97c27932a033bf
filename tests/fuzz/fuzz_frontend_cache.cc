// libFuzzer target: the front-end cache's frames file (frontend_cache_format.h),
// read with the checksum check off so the fuzzer reaches the parser. Bad input
// must end in BinaryFormatError, never a crash or an allocation beyond the input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "harness/frontend_cache_format.h"
#include "harness/io/binary_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace h = salsa::harness;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)h::ParseFrontEndFrames(bytes, "fuzz", /*verify_checksum=*/false);
  } catch (const h::BinaryFormatError&) {
  }
  try {
    (void)h::ParseFrontEndFrames(bytes, "fuzz", /*verify_checksum=*/true);
  } catch (const h::BinaryFormatError&) {
  }
  return 0;
}
