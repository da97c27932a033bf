// The feature objects of an apartment: posters, the fridge with photo
// magnets, books on a table or shelf (bodies named feature_<kind>_<k>).
#pragma once

#include <vector>

#include "sim/apartment/placer.h"

namespace salsa::sim::apartment {

// Each returns false when the room has no free wall slot for it.
bool Poster(Placer& p, int room, int image, double w, double h, double zc, double p_corner);
bool Fridge(Placer& p, int room, const std::vector<int>& magnets);
bool Books(Placer& p, int room);

}  // namespace salsa::sim::apartment
