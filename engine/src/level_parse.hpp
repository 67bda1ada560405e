#pragma once
#include "edi/engine/level.hpp"

#include <nlohmann/json.hpp>

namespace edi::engine {
/// Builds the Level from a schema-valid document. No semantic checks here.
[[nodiscard]] Level parse_level(const nlohmann::json& doc, const std::string& file);
}  // namespace edi::engine
