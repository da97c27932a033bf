// AneesBounds: the two-sided acceptance interval of the average NEES (normalised
// estimation error squared) over Monte-Carlo runs (Bar-Shalom, Li & Kirubarajan,
// "Estimation with Applications to Tracking and Navigation", 2001, §5.4.2).
//
// For a consistent filter each NEES ε_i = eᵢᵀ P⁻¹ eᵢ is χ²(dof); the sum of
// `runs` independent ones is χ²(dof·runs), so the average ε̄ = (1/runs) Σ ε_i
// lies, with probability `confidence`, in
//   [ F⁻¹((1 − c)/2; dof·runs) / runs,  F⁻¹((1 + c)/2; dof·runs) / runs ]
// where F⁻¹(·; k) is the χ²(k) quantile (Boost.Math). The interval narrows
// around dof as runs grows.
//
// Throws std::invalid_argument unless dof ≥ 1, runs ≥ 1 and 0 < confidence < 1.
#pragma once

#include "harness/stats/interval.h"

namespace salsa::harness::stats {

Interval AneesBounds(int dof, int runs, double confidence = 0.95);

}  // namespace salsa::harness::stats
