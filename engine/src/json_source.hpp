#pragma once
// Reading a JSON document from a file, with every failure turned into an InputError that
// names a line and column: empty files, junk, overflowing numbers, duplicate keys and
// nesting deep enough to exhaust the stack of a recursive consumer.

#include <nlohmann/json.hpp>

#include <string>

namespace edi::engine {

/// Deepest array/object nesting accepted. Real levels need about 6.
inline constexpr int kMaxJsonDepth = 64;

[[nodiscard]] std::string read_text_file(const std::string& path);
[[nodiscard]] nlohmann::json parse_json_text(const std::string& text, const std::string& file);

/// RFC 6901 pointer from tokens.
[[nodiscard]] std::string json_pointer(const std::vector<std::string>& tokens);

}  // namespace edi::engine
