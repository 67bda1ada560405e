#pragma once
// Office floors from a seed (`edi generate`): corridors straight, L, T or crossing, their
// junctions abutting or overlapping; rooms on both sides with one or two doors; furniture
// the map knows or not; people standing and walking; carts; wet patches; doors closed that
// the map believes open (where another way exists) and doors the map misplaces along their
// wall; a goto, fetch or localize task with a time limit fair to its route; and the whole
// floor mirrored or turned. The same seed gives the same file, bit for bit, and every
// generated level passes `edi check`.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace edi::engine {

enum class GenerateKind { any, go_to, fetch, localize };

/// "goto", "fetch", "localize" or "any"; nothing for another word.
[[nodiscard]] std::optional<GenerateKind> generate_kind(const std::string& word);

/// The level of `seed`: a valid edi-level/1 document, named gen_<kind>_<seed>. Pinned by
/// "generate: 2,000 seeds, every level valid, the same seed the same file"
/// (tests/engine/generator_test.cpp).
[[nodiscard]] nlohmann::ordered_json generate_level(std::uint64_t seed, GenerateKind kind);

}  // namespace edi::engine
