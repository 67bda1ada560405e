#pragma once
#include "edi/engine/level.hpp"

#include <string>
#include <vector>

namespace edi::engine {
/// Runs the format's semantic checks, attaches doors to walls and derives `connects`.
/// Throws InputError for the first error; returns warnings as "/pointer: message".
[[nodiscard]] std::vector<std::string> check_level_semantics(Level& level);

/// True when a disc of `radius_m` can travel from `from` into `target` through the walls,
/// furniture and the doors for which `open(door)` holds.
[[nodiscard]] bool reachable(const Level& level, const Vec2& from, const Rect& target, double radius_m,
                             const std::function<bool(const DoorDef&)>& open);
}  // namespace edi::engine
