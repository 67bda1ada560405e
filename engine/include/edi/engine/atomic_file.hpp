#pragma once
// Writing output files safely: write to a temporary name beside the target, then rename,
// so an interrupted run never leaves a half-written file.

#include <string>
#include <string_view>

namespace edi::engine {

/// Writes `data` to `path` atomically. Throws InputError naming the path on failure
/// (an unwritable directory is bad input from the user's side).
void write_file_atomic(const std::string& path, std::string_view data);

/// Creates `dir` and its parents if needed; throws InputError if it cannot.
void ensure_directory(const std::string& dir);

}  // namespace edi::engine
