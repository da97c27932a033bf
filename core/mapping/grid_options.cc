#include "core/mapping/grid_options.h"

#include <cmath>

namespace salsa::mapping {

std::optional<std::string> GridOptions::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(cell_m) || cell_m <= 0.0) return "cell_m must be > 0";
  if (!finite(margin_m) || margin_m < 0.0) return "margin_m must be >= 0";
  if (!finite(log_odds_hit) || log_odds_hit <= 0.0) return "log_odds_hit must be > 0";
  if (!finite(log_odds_miss) || log_odds_miss >= 0.0) return "log_odds_miss must be < 0";
  if (!finite(log_odds_min) || log_odds_min >= 0.0) return "log_odds_min must be < 0";
  if (!finite(log_odds_max) || log_odds_max <= 0.0) return "log_odds_max must be > 0";
  if (!(occupied_threshold > 0.5 && occupied_threshold < 1.0))
    return "occupied_threshold must be in (0.5, 1)";
  if (!(free_threshold > 0.0 && free_threshold < 0.5)) return "free_threshold must be in (0, 0.5)";
  return std::nullopt;
}

}  // namespace salsa::mapping
