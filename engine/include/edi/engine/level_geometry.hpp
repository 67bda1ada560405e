#pragma once
// Geometry derived from a level: wall segments, door gaps cut out of them, and shape
// overlap tests used by the loader's checks and by the world builder.

#include "edi/engine/level.hpp"

#include <functional>
#include <vector>

namespace edi::engine {

/// A straight, solid piece of wall: a box of `thickness_m` around the segment a-b.
struct WallPiece {
  Vec2 a, b;
  double thickness_m = 0.15;
};

/// The segments of a polyline wall, with the closing one when `closed`.
[[nodiscard]] std::vector<std::pair<Vec2, Vec2>> wall_segments(const WallDef& wall);

/// The walls as solid pieces, with a gap cut for each door where `cut(door)` is true.
/// Pieces that meet at a polyline corner are lengthened by half the thickness so that
/// corners are closed; cut ends are not. Doors must already be attached to their walls.
[[nodiscard]] std::vector<WallPiece> cut_walls(const Level& level, const std::function<bool(const DoorDef&)>& cut);

/// Distance from p to the solid box of a wall piece (0 inside).
[[nodiscard]] double distance_to_piece(const Vec2& p, const WallPiece& piece);

/// Distance from p to an oriented box (0 inside).
[[nodiscard]] double distance_to_box(const Vec2& p, const Vec2& center, const Vec2& size, double angle_rad);

/// The leaf that fills a door's gap when it is closed.
[[nodiscard]] WallPiece door_leaf(const DoorDef& door);

}  // namespace edi::engine
