#include "run_deflate.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

namespace edi::render::detail {
namespace {

// A Huffman code as deflate's bit stream wants it: bit-reversed, least significant bit
// first, with any extra bits above it.
struct Code {
  std::uint32_t bits = 0;
  int n = 0;
};

std::uint32_t reversed(std::uint32_t code, int n) {
  std::uint32_t r = 0;
  for (int i = 0; i < n; ++i, code >>= 1) r = (r << 1) | (code & 1);
  return r;
}

// RFC 1951 §3.2.6: the fixed literal/length code.
Code fixed_symbol(int s) {
  if (s < 144) return {reversed(0x30 + s, 8), 8};
  if (s < 256) return {reversed(0x190 + s - 144, 9), 9};
  if (s < 280) return {reversed(s - 256, 7), 7};
  return {reversed(0xc0 + s - 280, 8), 8};
}

struct Tables {
  std::array<Code, 256> literal;
  std::array<Code, 259> length;  // for match lengths 3..258: the symbol and its extra bits
  Code end;
  Tables() {
    for (int s = 0; s < 256; ++s) literal[s] = fixed_symbol(s);
    end = fixed_symbol(256);
    static constexpr int base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                     31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int len = 3; len <= 258; ++len) {
      int c = 28;
      while (base[c] > len) --c;
      const Code s = fixed_symbol(257 + c);
      length[static_cast<std::size_t>(len)] = {s.bits | (static_cast<std::uint32_t>(len - base[c]) << s.n),
                                               s.n + extra[c]};
    }
  }
};

// Distances are fixed five-bit codes with extra bits (RFC 1951 §3.2.5). 1 <= d <= 32768.
Code distance_code(std::size_t d) {
  static constexpr int base[30] = {1,    2,    3,    4,    5,    7,    9,    13,    17,    25,
                                   33,   49,   65,   97,   129,  193,  257,  385,   513,   769,
                                   1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  int c = 29;
  while (static_cast<std::size_t>(base[c]) > d) --c;
  const int extra = c < 4 ? 0 : c / 2 - 1;
  return {reversed(static_cast<std::uint32_t>(c), 5) | (static_cast<std::uint32_t>(d - base[c]) << 5), 5 + extra};
}

// How many bytes from `a` equal those from `b`, up to `max`, eight at a time.
std::size_t match_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  std::size_t k = 0;
  for (; k + 8 <= max; k += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + k, 8);
    std::memcpy(&y, b + k, 8);
    if (const std::uint64_t d = x ^ y) {
      // The first differing byte: the lowest on a little-endian machine, the highest on a big one.
      if constexpr (std::endian::native == std::endian::little)
        return k + static_cast<std::size_t>(__builtin_ctzll(d) >> 3);
      else
        return k + static_cast<std::size_t>(__builtin_clzll(d) >> 3);
    }
  }
  while (k < max && a[k] == b[k]) ++k;
  return k;
}

class BitWriter {
public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  // At most 32 bits at a time; whole bytes leave four at a time.
  void put(std::uint32_t bits, int n) {
    acc_ |= static_cast<std::uint64_t>(bits) << used_;
    used_ += n;
    if (used_ >= 32) {
      for (int i = 0; i < 4; ++i) *out_++ = static_cast<std::uint8_t>(acc_ >> (8 * i));
      acc_ >>= 32;
      used_ -= 32;
    }
  }
  std::uint8_t* flush() {
    for (; used_ > 0; used_ -= 8, acc_ >>= 8) *out_++ = static_cast<std::uint8_t>(acc_);
    used_ = 0;
    return out_;
  }

private:
  std::uint8_t* out_;
  std::uint64_t acc_ = 0;
  int used_ = 0;
};

}  // namespace

std::size_t zlib_runs(const std::uint8_t* in, std::size_t n, std::size_t line, std::size_t pixel_bytes,
                      std::vector<std::uint8_t>& out) {
  static const Tables t;
  // The worst case is all literals of nine bits; then the end code, a partial byte, the
  // zlib header and trailer, and the writer's four-byte stores.
  const std::size_t bound = 2 + n + n / 8 + 16;
  if (out.size() < bound) out.resize(bound);
  out[0] = 0x78;  // deflate, 32 KiB window, no dictionary, "fastest" (RFC 1950)
  out[1] = 0x01;
  BitWriter w(out.data() + 2);
  w.put(0b011, 3);  // the only block, and the last: BFINAL = 1, BTYPE = 01 (fixed Huffman)
  const bool left_ok = pixel_bytes >= 1 && pixel_bytes <= 32768, up_ok = line >= 1 && line <= 32768;
  const Code left = left_ok ? distance_code(pixel_bytes) : Code{}, up = up_ok ? distance_code(line) : Code{};
  for (std::size_t i = 0; i < n;) {
    const std::size_t max = std::min<std::size_t>(258, n - i);
    const std::size_t run_left = left_ok && i >= pixel_bytes ? match_length(in + i, in + i - pixel_bytes, max) : 0;
    const std::size_t run_up = up_ok && i >= line ? match_length(in + i, in + i - line, max) : 0;
    if (run_left >= 3 && run_left >= run_up) {
      w.put(t.length[run_left].bits, t.length[run_left].n);
      w.put(left.bits, left.n);
      i += run_left;
    } else if (run_up >= 3) {
      w.put(t.length[run_up].bits, t.length[run_up].n);
      w.put(up.bits, up.n);
      i += run_up;
    } else {
      w.put(t.literal[in[i]].bits, t.literal[in[i]].n);
      ++i;
    }
  }
  w.put(t.end.bits, t.end.n);
  std::uint8_t* end = w.flush();
  const std::uint32_t adler = libdeflate_adler32(1, in, n);
  for (int s = 24; s >= 0; s -= 8) *end++ = static_cast<std::uint8_t>(adler >> s);
  return static_cast<std::size_t>(end - out.data());
}

}  // namespace edi::render::detail
