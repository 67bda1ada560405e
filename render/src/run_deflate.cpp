#include "run_deflate.hpp"

#include "run_deflate_segment.hpp"

#include <libdeflate.h>

namespace edi::render::detail {

#if defined(EDI_RUN_DEFLATE_AVX2)
void encode_segment_avx2(BitWriter& w, const Segment& s);  // run_deflate_avx2.cpp
#endif

namespace {
// The segment loop for this processor: chosen once.
void encode_segment_here(BitWriter& w, const Segment& s) {
#if defined(EDI_RUN_DEFLATE_AVX2)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return encode_segment_avx2(w, s);
#endif
  encode_segment(w, s);
}
}  // namespace

RunDeflate::RunDeflate(std::uint8_t* out, std::size_t row_bytes, std::size_t pixel_bytes)
    : out_(out), row_bytes_(row_bytes), pixel_bytes_(pixel_bytes) {
  out_[0] = 0x78;  // deflate, 32 KiB window, no dictionary, "fastest" (RFC 1950)
  out_[1] = 0x01;
  bits_.at = out_ + 2;
  left_ok_ = pixel_bytes >= 1 && pixel_bytes <= 32768;
  up_ok_ = row_bytes + 1 <= 32768;
  bits_.put(0b011, 3);  // the only block, and the last: BFINAL = 1, BTYPE = 01 (fixed Huffman)
}

RunDeflate::RunDeflate(std::uint8_t* out, std::size_t row_bytes, std::size_t pixel_bytes, TailCache* cache,
                       std::size_t height)
    : RunDeflate(out, row_bytes, pixel_bytes) {
  cache_ = cache;
  height_ = height;
  if (cache_) ++cache_->frame_;
}

std::vector<TailCache::Slot>& TailCache::slots(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t height) {
  if (row_bytes != row_bytes_ || pixel_bytes != pixel_bytes_ || height != slots_.size()) {
    row_bytes_ = row_bytes;
    pixel_bytes_ = pixel_bytes;
    slots_.assign(height, Slot{});
  }
  return slots_;
}

// The stream's bits from `from_bit` to where `w` is now, into the slot: those before w.at
// are in memory, the rest in w.acc.
void RunDeflate::keep(TailCache::Slot& s, const Bits& w, std::size_t from_bit) const {
  const std::size_t flushed = static_cast<std::size_t>(w.at - out_), to_bit = w.position(out_);
  auto byte = [&](std::size_t b) {
    return b < flushed ? out_[b] : static_cast<std::uint8_t>(w.acc >> (8 * (b - flushed)));
  };
  s.bits.clear();
  for (std::size_t pos = from_bit; pos < to_bit; pos += 32) {
    std::uint64_t v = 0;
    const std::size_t b0 = pos / 8, b1 = std::min((to_bit + 7) / 8, b0 + 5);
    for (std::size_t b = b0; b < b1; ++b) v |= static_cast<std::uint64_t>(byte(b)) << (8 * (b - b0));
    v >>= pos % 8;
    const std::size_t n = std::min<std::size_t>(32, to_bit - pos);
    s.bits.push_back(static_cast<std::uint32_t>(n == 32 ? v : v & ((std::uint64_t{1} << n) - 1)));
  }
  s.n_bits = to_bit - from_bit;
}

void RunDeflate::replay(Bits& w, const TailCache::Slot& s) {
  const std::size_t whole = s.n_bits / 32;
  for (std::size_t k = 0; k < whole; ++k) w.put(s.bits[k], 32);
  if (const int rest = static_cast<int>(s.n_bits % 32)) w.put(s.bits[whole], rest);
}

void RunDeflate::rows(const std::uint8_t* first, std::size_t stride, std::size_t n) {
  static const Tables t;
  const std::uint8_t filter = 0;
  const std::size_t row_bytes = row_bytes_, pb = left_ok_ ? pixel_bytes_ : row_bytes_;
  const std::size_t cut = cache_ ? std::min(cache_->from_, row_bytes) : row_bytes;
  const std::size_t left_d = left_ok_ ? pixel_bytes_ : 0, up_d = up_ok_ ? row_bytes + 1 : 0;
  Bits w = bits_;
  for (std::size_t y = 0; y < n; ++y, ++y_) {
    const std::uint8_t* row = first + y * stride;
    const std::uint8_t* above = up_ok_ ? previous_ : nullptr;  // `line` back in the stream
    previous_ = row;
    w.put(t.literal[0].bits, t.literal[0].n);
    adler_ = libdeflate_adler32(libdeflate_adler32(adler_, &filter, 1), row, row_bytes);
    encode_segment_here(w, {row, above, 0, cut, left_d, up_d});
    if (cut == row_bytes) continue;
    // The tail (see TailCache): copied where it is as it was, else written and kept.
    const std::size_t tail = row_bytes - cut;
    const std::uint8_t* left_px = cut >= pb ? row + cut - pb : nullptr;
    if (y_ >= height_) {
      encode_segment_here(w, {row, above, cut, row_bytes, left_d, up_d});
      continue;
    }
    auto& slots = cache_->slots(row_bytes, pixel_bytes_, height_);
    TailCache::Slot& slot = slots[y_];
    const std::size_t head = left_px ? pb : 0;
    const bool same = slot.valid && slot.has_above == (above != nullptr) && slot.bytes.size() == head + tail &&
                      std::memcmp(slot.bytes.data() + head, row + cut, tail) == 0 &&
                      (!left_px || std::memcmp(slot.bytes.data(), left_px, pb) == 0);
    const std::uint64_t above_changed = y_ > 0 ? slots[y_ - 1].changed : 0;
    if (same && (!above || slot.above_changed == above_changed)) {
      replay(w, slot);
      continue;
    }
    const std::size_t from_bit = w.position(out_);
    encode_segment_here(w, {row, above, cut, row_bytes, left_d, up_d});
    if (!same) {
      slot.bytes.assign(row + cut - head, row + row_bytes);
      slot.changed = cache_->frame_;
      slot.has_above = above != nullptr;
    }
    slot.above_changed = above_changed;
    keep(slot, w, from_bit);
    slot.valid = true;
  }
  bits_ = w;
}

std::size_t RunDeflate::finish() {
  static const Tables t;
  Bits& w = bits_;
  w.put(t.end.bits, t.end.n);
  for (; w.used > 0; w.used -= 8, w.acc >>= 8) *w.at++ = static_cast<std::uint8_t>(w.acc);
  w.used = 0;
  for (int s = 24; s >= 0; s -= 8) *w.at++ = static_cast<std::uint8_t>(adler_ >> s);
  return static_cast<std::size_t>(w.at - out_);
}

}  // namespace edi::render::detail
