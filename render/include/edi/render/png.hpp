#pragma once
// PNG encoding with libpng. zlib dominates the cost of a frame, so the default level is
// fast (1); files are written through a temporary name and renamed.

#include <cstdint>
#include <string>
#include <vector>

namespace edi::render {

/// An 8-bit RGBA image, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  [[nodiscard]] std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  [[nodiscard]] const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// Encodes to an RGB PNG (the alpha channel is dropped: frames are opaque). `zlib_level`
/// is libdeflate's, 0..12 (1: fastest that compresses; 9 and up: smallest).
[[nodiscard]] std::string encode_png(const Image& image, int zlib_level = 1);
/// Decodes PNG bytes (tests, tools). Throws std::runtime_error on a bad stream.
[[nodiscard]] Image decode_png(const std::string& bytes);
/// encode_png, then an atomic write. Throws edi::engine::InputError if the path is unwritable.
void write_png(const std::string& path, const Image& image, int zlib_level = 1);

}  // namespace edi::render
