// Non-feature clutter (sofa, TV, cabinets, wardrobes, tables, chairs,
// plants) and distractors that tempt a detector (wallpaper panel, floor
// tiles, window-like panels, plain panels). None is a feature_ body.
#pragma once

#include "sim/apartment/placer.h"

namespace salsa::sim::apartment {

// Each returns false when no free place was found in the room.
bool Sofa(Placer& p, int room);
bool Cabinet(Placer& p, int room);
bool Wardrobe(Placer& p, int room);
bool Tv(Placer& p, int room);
bool DiningTable(Placer& p, int room);
bool CoffeeTable(Placer& p, int room);
bool Plant(Placer& p, int room);
bool WallpaperPanel(Placer& p, int room, int variant);
bool FloorTiles(Placer& p, int room, int variant);
bool Window(Placer& p, int room);
bool Panel(Placer& p, int room);

}  // namespace salsa::sim::apartment
