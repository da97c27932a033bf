// Furnishing a layout: room roles, wall and floor materials, feature objects
// (posters, a fridge with photo magnets, books on a table), non-feature clutter
// and distractors, placed so that no two objects intersect and no doorway is
// blocked. Lights too.
#pragma once

#include <string>

#include "sim/apartment/apartment.h"
#include "sim/apartment/rng.h"

namespace salsa::sim::apartment {

// Fills a->room_roles, materials, textures (names and sizes only), objects,
// lights. False (and *why) when this draw cannot hold the poster count.
bool Furnish(Rng& rng, Apartment* a, std::string* why);

// Door keep-out zones: the floor in front of each doorway, on both sides.
std::vector<Box> DoorKeepOuts(const Layout& layout);

}  // namespace salsa::sim::apartment
