// An apartment's floor plan: K rooms from a random guillotine partition of the
// outer rectangle, doorways on shared walls, and the wall boxes that realise it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/apartment/box.h"
#include "sim/apartment/rng.h"

namespace salsa::sim::apartment {

inline constexpr double kWallHeightM = 2.5;
inline constexpr double kDoorHeightM = 2.1;
inline constexpr double kInnerLeafM = 0.05;  // each room's own leaf of an inner wall (0.1 m in all)
inline constexpr double kOuterWallM = 0.1;   // outer walls lie outside [0, W] x [0, H]

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
  double CentreX() const { return 0.5 * (x0 + x1); }
  double CentreY() const { return 0.5 * (y0 + y1); }
  bool Contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct Room {
  std::string name;  // "room_0" ...
  Rect cell;         // the partition cell (wall centre lines)
  Rect interior;     // free floor inside its walls
};

// A doorway in the wall on the line x = line (vertical: the wall runs along y)
// or y = line, between two rooms.
struct Door {
  int room_a = 0, room_b = 0;
  bool vertical = false;
  double line = 0;    // the wall's centre line, metres
  double centre = 0;  // the doorway's centre along the wall, metres
  double width = 0;   // the opening, metres
  // The doorway's centre point and a point `depth` metres into room_a / room_b.
  double CentreX() const { return vertical ? line : centre; }
  double CentreY() const { return vertical ? centre : line; }
};

// The four sides of a room, each facing into it.
enum class Side { kSouth, kNorth, kWest, kEast };

struct WallBox {
  std::string name;
  Box box;
  int room = -1;  // whose colour it carries
};

struct Layout {
  double width_m = 0, height_m = 0;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<WallBox> walls;
  // Room graph edges that could hold a door (pairs sharing enough wall), for the record.
  std::vector<std::pair<int, int>> adjacency;
};

// Draws a layout; nullopt when this draw cannot hold the rooms or a cycle (the
// caller redraws with another sub-seed).
std::optional<Layout> DrawLayout(Rng& rng, double width_m, double height_m, int rooms,
                                 double door_min_m, double door_max_m);

// Room index containing (x, y) in its interior, or -1.
int RoomAt(const Layout& layout, double x, double y);

// The interval [lo, hi] along a room side that is solid wall face, split at doorways.
struct WallSpan {
  int room = 0;
  Side side = Side::kSouth;
  double line = 0;  // the face coordinate (x for west/east, y for south/north)
  double lo = 0, hi = 0;
};
std::vector<WallSpan> WallSpans(const Layout& layout);

// True when the room graph given by the doors is connected.
bool DoorsConnect(const Layout& layout);

}  // namespace salsa::sim::apartment
