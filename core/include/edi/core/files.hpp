#pragma once
// Reading a whole file, the one way every part of Edi does it (rule files, schemas, plans,
// levels' plan files, the executable's own bytes).

#include <optional>
#include <string>

namespace edi {

/// The file's bytes as they are (binary), or nothing when it cannot be opened.
[[nodiscard]] std::optional<std::string> read_file(const std::string& path);

}  // namespace edi
