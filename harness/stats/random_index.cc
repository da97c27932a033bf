#include "harness/stats/random_index.h"

#include <stdexcept>

namespace salsa::harness::stats {

std::uint64_t UniformIndex(std::mt19937_64& rng, std::uint64_t bound) {
  if (bound == 0) throw std::invalid_argument("UniformIndex: bound must be >= 1");
  static_assert(std::mt19937_64::min() == 0 && std::mt19937_64::max() == UINT64_MAX);
  unsigned __int128 m = static_cast<unsigned __int128>(rng()) * bound;
  auto low = static_cast<std::uint64_t>(m);
  if (low < bound) {
    const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
    while (low < threshold) {
      m = static_cast<unsigned __int128>(rng()) * bound;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

}  // namespace salsa::harness::stats
