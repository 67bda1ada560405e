#pragma once
// A zlib stream (RFC 1950/1951) for images of flat colour, written in one pass: each byte
// is either a literal or the start of a run that repeats the pixel to its left or the row
// above, coded with deflate's fixed Huffman table. No hash table, no Huffman tables to
// build: three to four times faster than libdeflate's fastest level on Edi's frames, for
// files 20-30 % larger. Internal to edi_render (png.cpp).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace edi::render::detail {

/// Deflate's bit stream, at most 32 bits at a time; whole bytes leave four at a time, least
/// significant first. The encoder works on a copy in locals, which the compiler keeps in
/// registers, and stores it back once.
struct BitWriter {
  std::uint64_t acc = 0;
  int used = 0;
  std::uint8_t* at = nullptr;
  void put(std::uint32_t bits, int n) {
    acc |= static_cast<std::uint64_t>(bits) << used;
    used += n;
    if (used >= 32) {
      std::uint8_t bytes[4];
      for (int i = 0; i < 4; ++i) bytes[i] = static_cast<std::uint8_t>(acc >> (8 * i));
      std::memcpy(at, bytes, 4);
      at += 4;
      acc >>= 32;
      used -= 32;
    }
  }
  [[nodiscard]] std::size_t position(const std::uint8_t* start) const {
    return static_cast<std::size_t>(at - start) * 8 + static_cast<std::size_t>(used);
  }
};

/// Bytes [lo, hi) of a row to code; runs repeat the pixel `left_distance` bytes back or the
/// row above, `up_distance` back in the stream (0: none of that kind).
struct Segment {
  const std::uint8_t* row;
  const std::uint8_t* above;  ///< the row above, or null
  std::size_t lo, hi, left_distance, up_distance;
};

/// Each row's stream from a given byte to the row's end (a frame's HUD panel), kept for the
/// next frame of the same size. No run crosses into that tail, so its bits depend only on its
/// bytes, the same bytes of the row above, and the pixel before it; where all three are as
/// they were, the bits are copied instead of found again. A HUD changes a few of its lines
/// from one frame to the next, and its anti-aliased text costs more to encode than the map
/// beside it. The stream is the same whether anything was kept or not (png_test).
class TailCache {
public:
  explicit TailCache(std::size_t from_byte) : from_(from_byte) {}

private:
  friend class RunDeflate;
  // A row's tail as last written: its bytes and the pixel before it, the frame they last
  // changed in, and that of the row above when the bits were found. The row above is as it
  // was then exactly when its `changed` is still that frame: it has matched every frame since.
  struct Slot {
    bool valid = false, has_above = false;
    std::vector<std::uint8_t> bytes;  // the pixel before the tail (if any), then the tail
    std::uint64_t changed = 0, above_changed = 0;
    std::vector<std::uint32_t> bits;
    std::size_t n_bits = 0;
  };
  std::size_t from_;
  std::size_t row_bytes_ = 0, pixel_bytes_ = 0;
  std::uint64_t frame_ = 0;
  std::vector<Slot> slots_;
  std::vector<Slot>& slots(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t height);
};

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
  /// The same, reading and keeping rows' tails in `cache` for an image `height` rows high.
  RunDeflate(std::uint8_t* out, std::size_t row_bytes, std::size_t pixel_bytes, TailCache* cache, std::size_t height);
  /// `n` rows from `first`, `stride` bytes apart.
  void rows(const std::uint8_t* first, std::size_t stride, std::size_t n);
  /// The stream's length from `out`.
  std::size_t finish();

private:
  using Bits = BitWriter;
  void keep(TailCache::Slot& s, const Bits& w, std::size_t from_bit) const;
  static void replay(Bits& w, const TailCache::Slot& s);
  std::uint8_t* out_;
  Bits bits_;
  std::size_t row_bytes_, pixel_bytes_;
  bool left_ok_ = false, up_ok_ = false;
  const std::uint8_t* previous_ = nullptr;
  std::uint32_t adler_ = 1;
  TailCache* cache_ = nullptr;
  std::size_t height_ = 0, y_ = 0;
};

}  // namespace edi::render::detail
