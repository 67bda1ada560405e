#pragma once
// Loading an `edi-level/1` file: JSON syntax, then the schema (valijson), then the semantic
// checks of the level format. Any failure throws InputError naming the JSON Pointer.

#include "edi/core/mind_registry.hpp"
#include "edi/engine/level.hpp"

#include <string>
#include <vector>

namespace edi::engine {

struct LoadedLevel {
  Level level;
  std::vector<std::string> warnings;  ///< "FILE: /pointer: message" lines; not fatal
};

/// Loads and validates a level file. Throws InputError.
[[nodiscard]] LoadedLevel load_level(const std::string& path);
/// The same, from text already in memory; `file` names it in messages.
[[nodiscard]] LoadedLevel load_level_text(const std::string& text, const std::string& file);

/// What only the mind that will run the level can check (MindType::check: its plan parses,
/// its planner finds a way), as the level's input error: a bad file at its line and column,
/// no way as the task's pointer. No way is no error when a warning says a door event opens
/// the way later. Throws InputError.
void check_for_mind(const LoadedLevel& loaded, const MindType& type);

/// True for a JSON Schema document (such as levels/level.schema.json), which sits beside
/// the levels and is skipped by `edi check` and `edi batch` over a glob.
[[nodiscard]] bool is_json_schema_file(const std::string& path);

}  // namespace edi::engine
