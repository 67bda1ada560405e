#pragma once
// A zlib stream (RFC 1950/1951) for images of flat colour, written in one pass: each byte
// is either a literal or the start of a run that repeats the pixel to its left or the row
// above, coded with deflate's fixed Huffman table. No hash table, no Huffman tables to
// build: three to four times faster than libdeflate's fastest level on Edi's frames, for
// files 20-30 % larger. Internal to edi_render (png.cpp).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace edi::render::detail {

/// Compresses `n` bytes of scanlines, `line` bytes each (a filter byte and the pixels),
/// with pixels `pixel_bytes` wide, into the start of `out` (grown when too small, never
/// shrunk: a frame's buffer is reused without being cleared again); returns the stream's
/// length. Any input is valid; what decompresses is always `in` exactly.
std::size_t zlib_runs(const std::uint8_t* in, std::size_t n, std::size_t line, std::size_t pixel_bytes,
                      std::vector<std::uint8_t>& out);

}  // namespace edi::render::detail
