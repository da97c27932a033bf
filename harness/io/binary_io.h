// Little binary streams for salsa's own cache files: ByteWriter appends
// fixed-size values in the machine's byte order; ByteReader reads them back
// and throws BinaryFormatError (never reads past the end, never allocates more
// than the bytes left could hold) on a short or malformed input.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace salsa::harness {

struct BinaryFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  template <typename T>
  void Put(T v) {
    static_assert(std::is_arithmetic_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void PutBytes(const void* data, std::size_t n) {
    bytes_.append(static_cast<const char*>(data), n);
  }
  void PutString(std::string_view s) {
    Put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  template <typename T>
  T Get(const char* what) {
    static_assert(std::is_arithmetic_v<T>);
    Need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  // A count of items of `item_bytes` each that must fit in what is left, and
  // at most `max`.
  std::size_t Count(const char* what, std::size_t item_bytes, std::size_t max) {
    const auto n = Get<std::uint64_t>(what);
    if (n > max || (item_bytes > 0 && n > left() / item_bytes))
      throw BinaryFormatError(std::string(what) + ": count " + std::to_string(n) +
                              " is larger than the file can hold");
    return static_cast<std::size_t>(n);
  }
  void GetBytes(void* out, std::size_t n, const char* what) {
    Need(n, what);
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string GetString(const char* what, std::size_t max = 1 << 20) {
    const std::size_t n = Count(what, 1, max);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::size_t left() const { return bytes_.size() - pos_; }
  std::size_t pos() const { return pos_; }

 private:
  void Need(std::size_t n, const char* what) const {
    if (n > left())
      throw BinaryFormatError(std::string("truncated at ") + what + " (byte " +
                              std::to_string(pos_) + ")");
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

}  // namespace salsa::harness
