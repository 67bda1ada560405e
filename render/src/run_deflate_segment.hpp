#pragma once
// The inner loop of run_deflate.cpp, and what it needs, compiled twice: for any x86-64 (SSE2)
// in run_deflate.cpp, and with AVX2 in run_deflate_avx2.cpp, which run_deflate.cpp calls on a
// processor that has it. Everything here has internal linkage, so that neither translation
// unit's code is taken for the other's. The two make the same decisions: the same stream.

#include "run_deflate.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
#include <immintrin.h>
#endif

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

// How many bytes from `a` equal those from `b`, up to `max`: 32 at a time with AVX2, sixteen
// with SSE2 (every x86-64 has it), eight elsewhere. Most of a frame is runs of flat colour,
// and this comparing is most of the encoder's time.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline std::size_t
match_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  std::size_t k = 0;
#if defined(__AVX2__)
  for (; k + 32 <= max; k += 32) {
    const __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + k));
    const __m256i y = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + k));
    const auto same = static_cast<unsigned>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(x, y)));
    if (same != 0xffffffffu) return k + static_cast<std::size_t>(__builtin_ctz(~same));
  }
#endif
#if defined(__SSE2__)
  for (; k + 16 <= max; k += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + k));
    const __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + k));
    const auto same = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, y)));
    if (same != 0xffffu) return k + static_cast<std::size_t>(__builtin_ctz(~same));
  }
#endif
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

// match_length where a run shorter than three bytes counts as none (deflate's shortest):
// three bytes compared inline first, as at a literal both runs fail at once.
inline std::size_t run_of(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  if (max < 4) {
    if (max < 3 || a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) return 0;
    return max == 3 || a[3] != b[3] ? 3 : 4;
  }
  std::uint32_t x, y;  // four bytes at once; the first three decide
  std::memcpy(&x, a, 4);
  std::memcpy(&y, b, 4);
  const std::uint32_t d = x ^ y;
  if constexpr (std::endian::native == std::endian::little) {
    if (d & 0x00ffffffu) return 0;
  } else {
    if (d & 0xffffff00u) return 0;
  }
  return match_length(a, b, max);
}

#if defined(__SSE2__)
// Bit j set where a run of at least three bytes starts at a + j, repeating l + j (the pixel
// to the left) or u + j (the row above), for j < 16: a, l and u readable 18 bytes on.
inline unsigned run_starts(const std::uint8_t* a, const std::uint8_t* l, const std::uint8_t* u) {
  auto eq = [](const std::uint8_t* x, const std::uint8_t* y) {
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(x)), _mm_loadu_si128(reinterpret_cast<const __m128i*>(y)))));
  };
  const unsigned from_left = eq(a, l) & eq(a + 1, l + 1) & eq(a + 2, l + 2);
  const unsigned from_above = eq(a, u) & eq(a + 1, u + 1) & eq(a + 2, u + 2);
  return from_left | from_above;
}
#endif

// Bytes [lo, hi) of a row as literals and runs, none past hi.
inline void encode_segment(BitWriter& w, const Segment& s) {
  static const Tables t;
  const Code left = s.left_distance ? distance_code(s.left_distance) : Code{};
  const Code up = s.up_distance ? distance_code(s.up_distance) : Code{};
  const std::size_t pb = s.left_distance ? s.left_distance : s.hi;
  const std::uint8_t *row = s.row, *above = s.above;
  const std::size_t hi = s.hi;
  for (std::size_t i = s.lo; i < hi;) {
    const std::size_t max = std::min<std::size_t>(258, hi - i);
    const std::size_t run_left = i >= pb ? run_of(row + i, row + i - pb, max) : 0;
    // A run to the left as long as a match goes is taken as it is: the row above could
    // only tie (most of a frame is flat colour, so this halves the comparing).
    const std::size_t run_up = above && run_left < max ? run_of(row + i, above + i, max) : 0;
    if (run_left >= 3 && run_left >= run_up) {
      w.put(t.length[run_left].bits, t.length[run_left].n);
      w.put(left.bits, left.n);
      i += run_left;
    } else if (run_up >= 3) {
      w.put(t.length[run_up].bits, t.length[run_up].n);
      w.put(up.bits, up.n);
      i += run_up;
    } else {
      w.put(t.literal[row[i]].bits, t.literal[row[i]].n);
      ++i;
#if defined(__SSE2__)
      // After a literal, more usually follow (anti-aliased text, blended edges): sixteen
      // positions at a time, every literal up to the first where a run of three starts,
      // without a branch per byte. The same decisions as the loop above.
      while (above && i >= pb && i + 18 <= hi) {
        const unsigned starts = run_starts(row + i, row + i - pb, above + i);
        const int k = starts ? __builtin_ctz(starts) : 16;
        for (int j = 0; j < k; ++j) w.put(t.literal[row[i + j]].bits, t.literal[row[i + j]].n);
        i += static_cast<std::size_t>(k);
        if (starts) break;
      }
#endif
    }
  }
}

}  // namespace
}  // namespace edi::render::detail
