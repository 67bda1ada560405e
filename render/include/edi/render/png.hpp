#pragma once
// PNG encoding and decoding. Compressing dominates the cost of a frame, so frames are
// compressed fast and stills small; files are written through a temporary name and renamed.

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
  [[nodiscard]] const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

/// How a PNG is compressed.
enum class PngCompression {
  fast,   ///< runs of the pixel to the left or of the row above only: for frames
  small,  ///< libdeflate at level 9: for stills (the summary, `edi render`)
};

/// Encodes to an RGB PNG (the alpha channel is dropped: frames are opaque).
[[nodiscard]] std::string encode_png(const Image& image, PngCompression compression = PngCompression::fast);
/// Decodes PNG bytes (tests, tools). Throws std::runtime_error on a bad stream.
[[nodiscard]] Image decode_png(const std::string& bytes);
/// encode_png, then an atomic write. Throws edi::engine::InputError if the path is unwritable.
void write_png(const std::string& path, const Image& image, PngCompression compression = PngCompression::fast);

}  // namespace edi::render
