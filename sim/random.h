// Seeded noise streams: Box–Muller on std::mt19937_64, so numbers do not change
// with the standard library (std::normal_distribution differs between them).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>

namespace salsa::sim {

// Derives a stream's seed from the scenario seed and the stream's name
// (FNV-1a of the name mixed with splitmix64), so each noise source has its own
// independent, reproducible generator.
inline std::uint64_t DeriveSeed(std::uint64_t scenario_seed, std::string_view stream_name) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : stream_name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::uint64_t z = scenario_seed + 0x9e3779b97f4a7c15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed) : engine_(seed), seed_(seed) {}

  std::uint64_t seed() const { return seed_; }

  // A standard normal sample (Box–Muller, both outputs used).
  double Standard() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1;
    do {
      u1 = Uniform01();
    } while (u1 <= 0.0);
    const double u2 = Uniform01();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

  double Normal(double mean, double stddev) { return mean + stddev * Standard(); }

  // Uniform in [0, 1), 53 bits, independent of the standard library.
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace salsa::sim
