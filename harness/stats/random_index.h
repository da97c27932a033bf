// UniformIndex: an unbiased integer in [0, bound) from std::mt19937_64, the
// same on every machine and standard library (std::uniform_int_distribution's
// mapping is implementation-defined; the engine's output is fixed by the
// standard).
//
// Lemire's multiply-shift with rejection ("Fast random integer generation in
// an interval", ACM TOMACS 2019): for a 64-bit draw x, m = x·bound (128-bit);
// the index is m >> 64, and draws whose low half (m mod 2^64) is below
// 2^64 mod bound are rejected, which leaves every index with exactly
// ⌊2^64 / bound⌋ accepted draws.
#pragma once

#include <cstdint>
#include <random>

namespace salsa::harness::stats {

// bound must be ≥ 1 (std::invalid_argument otherwise).
std::uint64_t UniformIndex(std::mt19937_64& rng, std::uint64_t bound);

}  // namespace salsa::harness::stats
