#pragma once
// A zlib stream (RFC 1950/1951) for images of flat colour, written in one pass: each byte
// is either a literal or the start of a run that repeats the pixel to its left or the row
// above, coded with deflate's fixed Huffman table. No hash table, no Huffman tables to
// build: three to four times faster than libdeflate's fastest level on Edi's frames, for
// files 20-30 % larger. Internal to edi_render (png.cpp).

#include <cstddef>
#include <cstdint>

namespace edi::render::detail {

/// A zlib stream of an image's scanlines, each given filter byte 0 (none), written a few
/// rows at a time, top to bottom, so that each band of an image can be encoded while it is
/// still in the cache from being drawn. The image is read where it lies: no copy with the
/// filter bytes put in. Any input is valid; what decompresses is always the scanlines
/// exactly. The rows given last stay the row "above" the next: they must stay where they
/// are until then.
class RunDeflate {
public:
  /// The most a stream of `height` rows of `row_bytes` can take: every byte a literal of
  /// nine bits, the end code, a partial byte, the zlib header and trailer, and the
  /// writer's four-byte stores.
  [[nodiscard]] static std::size_t bound(std::size_t row_bytes, std::size_t height) {
    const std::size_t n = (row_bytes + 1) * height;
    return 2 + n + n / 8 + 16;
  }
  /// Writes into `out`, which holds at least bound(row_bytes, height) bytes; pixels are
  /// `pixel_bytes` wide.
  RunDeflate(std::uint8_t* out, std::size_t row_bytes, std::size_t pixel_bytes);
  /// `n` rows from `first`, `stride` bytes apart.
  void rows(const std::uint8_t* first, std::size_t stride, std::size_t n);
  /// The stream's length from `out`.
  std::size_t finish();

private:
  struct Bits {
    std::uint64_t acc = 0;
    int used = 0;
    std::uint8_t* at = nullptr;
    void put(std::uint32_t bits, int n);
  };
  std::uint8_t* out_;
  Bits bits_;
  std::size_t row_bytes_, pixel_bytes_;
  bool left_ok_ = false, up_ok_ = false;
  const std::uint8_t* previous_ = nullptr;
  std::uint32_t adler_ = 1;
};

}  // namespace edi::render::detail
