#include "core/mapping/grid_options.h"

#include <cmath>

#include "core/options_message.h"

namespace salsa::mapping {

using core::WithValue;

std::optional<std::string> GridOptions::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(cell_m) || cell_m <= 0.0) return WithValue("cell_m must be > 0", cell_m);
  if (!finite(margin_m) || margin_m < 0.0) return WithValue("margin_m must be >= 0", margin_m);
  if (!finite(log_odds_hit) || log_odds_hit <= 0.0)
    return WithValue("log_odds_hit must be > 0", log_odds_hit);
  if (!finite(log_odds_miss) || log_odds_miss >= 0.0)
    return WithValue("log_odds_miss must be < 0", log_odds_miss);
  if (!finite(log_odds_min) || log_odds_min >= 0.0)
    return WithValue("log_odds_min must be < 0", log_odds_min);
  if (!finite(log_odds_max) || log_odds_max <= 0.0)
    return WithValue("log_odds_max must be > 0", log_odds_max);
  if (!(occupied_threshold > 0.5 && occupied_threshold < 1.0))
    return WithValue("occupied_threshold must be in (0.5, 1)", occupied_threshold);
  if (!(free_threshold > 0.0 && free_threshold < 0.5))
    return WithValue("free_threshold must be in (0, 0.5)", free_threshold);
  return std::nullopt;
}

}  // namespace salsa::mapping
