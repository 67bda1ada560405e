#pragma once
// Writing output files safely. A regular file (or a new one) is written to a temporary
// name beside it, then renamed, so an interrupted run never leaves a half-written file. A
// symlink is followed and its target written so, the link staying a link. What is not a
// regular file (a character device such as /dev/null, a FIFO, a socket, and "-" for
// standard output) is written directly, streaming: nothing that is not a regular file is
// ever replaced. Pinned by the "output:" tests (tests/engine/atomic_file_test.cpp).

#include <string>
#include <string_view>

namespace edi::engine {

/// Writes `data` to `path` as the header says: atomically for a regular or a new file,
/// through a symlink to its target, directly to a device, a FIFO, a socket or "-"
/// (standard output). Throws InputError naming the path on failure (an unwritable
/// directory, a directory given as the file, a full disk).
void write_file_atomic(const std::string& path, std::string_view data);

/// Creates `dir` and its parents if needed; throws InputError if it cannot.
void ensure_directory(const std::string& dir);

}  // namespace edi::engine
