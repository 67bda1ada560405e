#pragma once
// A level mirrored or turned: every position, rect, heading, path, map offset and map
// rotation with it, so that the transformed floor is the same office seen in a mirror or
// from another side (`edi transform`). A mind without a bias passes it as often as the
// drawn one: the invariance suite runs every shipped level in each variant.

#include <nlohmann/json.hpp>

#include <string>

namespace edi::engine {

enum class LevelTransform { mirror_x, mirror_y, rotate_90, rotate_180, rotate_270 };

/// "mirror_x", "rot90", ...: the suffix a transformed level's name gets.
[[nodiscard]] const char* transform_suffix(LevelTransform t);

/// The level document `level` (valid edi-level/1) transformed. The floor stays in the
/// positive quadrant: mirror-x maps x to W - x; rotate-90 turns counter-clockwise and maps
/// (x, y) to (H - y, x) on an H x W floor. A task's plan file, relative to `from_dir` (the
/// input's directory), is made relative to `to_dir` (the output's). Coordinates are
/// rounded to 1e-9 m so that the file stays readable. Pinned by "transform: every shipped
/// level, mirrored or turned, is valid and the same office" (tests/engine/level_transform_test.cpp).
[[nodiscard]] nlohmann::ordered_json transform_level(const nlohmann::ordered_json& level, LevelTransform t,
                                                     const std::string& from_dir, const std::string& to_dir);

}  // namespace edi::engine
