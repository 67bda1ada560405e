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

/// Compresses an image's scanlines: `height` rows of `row_bytes` each, `stride` apart from
/// `rows`, each given filter byte 0 (none), with pixels `pixel_bytes` wide, into the start
/// of `out` (grown when too small, never shrunk: a frame's buffer is reused without being
/// cleared again); returns the stream's length. The image is read where it lies: no copy
/// with the filter bytes put in. Any input is valid; what decompresses is always the
/// scanlines exactly.
std::size_t zlib_rows(const std::uint8_t* rows, std::size_t stride, std::size_t row_bytes, std::size_t height,
                      std::size_t pixel_bytes, std::vector<std::uint8_t>& out);

/// zlib_rows a few rows at a time, top to bottom, so that each band of an image can be
/// encoded while it is still in the cache from being drawn. The rows given last stay the
/// row "above" the next: they must stay where they are until then.
class RunDeflate {
public:
  RunDeflate(std::vector<std::uint8_t>& out, std::size_t row_bytes, std::size_t height, std::size_t pixel_bytes);
  void rows(const std::uint8_t* first, std::size_t stride, std::size_t n);
  /// The stream's length in `out`.
  std::size_t finish();

private:
  void put(std::uint32_t bits, int n);  // at most 32 bits at a time
  std::vector<std::uint8_t>& out_;
  std::uint8_t* at_ = nullptr;
  std::size_t row_bytes_, pixel_bytes_;
  bool left_ok_ = false, up_ok_ = false;
  const std::uint8_t* previous_ = nullptr;
  std::uint64_t acc_ = 0;
  int used_ = 0;
  std::uint32_t adler_ = 1;
};

}  // namespace edi::render::detail
