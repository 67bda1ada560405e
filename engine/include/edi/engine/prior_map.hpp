#pragma once
// The robot's prior knowledge, derived from a level: each object's `map` key (known,
// offset, rotate_deg, state, position) plus the level's seeded global map noise.

#include "edi/core/mind_setup.hpp"
#include "edi/engine/level.hpp"

#include <cstdint>

namespace edi::engine {

[[nodiscard]] edi::PriorMap build_prior_map(const Level& level, std::uint64_t seed);
[[nodiscard]] edi::MindSetup build_mind_setup(const Level& level, std::uint64_t seed);

}  // namespace edi::engine
