#include "core/mapping/grid_options.h"

#include <cmath>

#include "core/options_message.h"

namespace salsa::mapping {

using core::WithValue;

std::optional<std::string> GridOptions::Validate() const {
  // A cell of 1 cm at the least: a grid's size is also bounded by kMaxGridCells
  // (grid_options.h), checked where the grid's extent is known.
  if (auto e = core::FirstError(
          {core::OutOfRange("cell_m", cell_m, core::Closed(0.01, 10)),
           core::OutOfRange("margin_m", margin_m, core::Closed(0, 100)),
           core::OutOfRange("log_odds_hit", log_odds_hit, core::OpenLow(0, 100)),
           core::OutOfRange("log_odds_miss", log_odds_miss, core::OpenHigh(-100, 0)),
           core::OutOfRange("log_odds_min", log_odds_min, core::OpenHigh(-100, 0)),
           core::OutOfRange("log_odds_max", log_odds_max, core::OpenLow(0, 100))}))
    return e;
  if (!(occupied_threshold > 0.5 && occupied_threshold < 1.0))
    return WithValue("occupied_threshold must be in (0.5, 1)", occupied_threshold);
  if (!(free_threshold > 0.0 && free_threshold < 0.5))
    return WithValue("free_threshold must be in (0, 0.5)", free_threshold);
  return std::nullopt;
}

}  // namespace salsa::mapping
