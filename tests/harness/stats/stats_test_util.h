// Test helpers for harness/stats: machine-independent normal samples (Box–Muller
// on 53-bit uniforms of std::mt19937_64; std::normal_distribution is
// implementation-defined).
#pragma once

#include <random>
#include <vector>

namespace salsa::harness::stats::testing {

std::vector<double> SeededNormals(int n, double mean, double sd, std::mt19937_64& rng);

}  // namespace salsa::harness::stats::testing
