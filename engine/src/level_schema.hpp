#pragma once
// Validation of a level document against levels/level.schema.json (embedded at build
// time), reporting only the most specific error, as FILE: /json/pointer: message.

#include <nlohmann/json.hpp>

#include <string>

namespace edi::engine {

[[nodiscard]] const nlohmann::json& level_schema_document();

/// Throws InputError for the most specific schema violation.
void validate_level_schema(const nlohmann::json& doc, const std::string& file);

}  // namespace edi::engine
