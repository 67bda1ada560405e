#pragma once
// PNG encoding and decoding. Compressing dominates the cost of a frame, so frames are
// compressed fast and stills small; files are written through a temporary name and renamed.

#include <cstdint>
#include <memory>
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
  fast,   ///< RGBA as it lies, runs of the pixel to the left or of the row above only: for frames
  small,  ///< RGB, libdeflate at level 6: for stills (the summary, `edi render`)
};

/// Encodes to a PNG: RGBA for `fast` (the image's alpha as it is: frames are opaque, 255
/// everywhere), RGB for `small` (the alpha dropped).
[[nodiscard]] std::string encode_png(const Image& image, PngCompression compression = PngCompression::fast);
/// encode_png(image, fast) a band of rows at a time, top to bottom, so that each band is
/// encoded while it is still in the cache from being drawn (a frame is megabytes; a band of
/// 32 rows, a hundred and sixty kilobytes). The same bytes as encode_png.
///
/// Given a PngFrameMemory that outlives it, the writer keeps there the stream of each row's
/// pixels from its column on, and copies those of the last frame's rows that are unchanged:
/// a recording's HUD panel differs little from one frame to the next, and its text is the
/// costliest part of a frame to encode. No run crosses into that column, so the bytes differ
/// from encode_png's; they are the same whether anything was kept or not.
class PngFrameMemory;
class PngFrameWriter {
public:
  explicit PngFrameWriter(const Image& image, PngFrameMemory* memory = nullptr);
  ~PngFrameWriter();
  PngFrameWriter(const PngFrameWriter&) = delete;
  PngFrameWriter& operator=(const PngFrameWriter&) = delete;
  /// Rows [y0, y1), following the rows given before.
  void rows(int y0, int y1);
  /// The PNG file's bytes, once every row is given.
  [[nodiscard]] std::string finish();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a PngFrameWriter keeps from one frame for the next, for one thread at a time: each
/// row's pixels from column `from_x` to the right edge.
class PngFrameMemory {
public:
  explicit PngFrameMemory(int from_x);
  ~PngFrameMemory();
  PngFrameMemory(const PngFrameMemory&) = delete;
  PngFrameMemory& operator=(const PngFrameMemory&) = delete;

private:
  friend class PngFrameWriter;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Decodes PNG bytes (tests, tools). Throws std::runtime_error on a bad stream.
[[nodiscard]] Image decode_png(const std::string& bytes);
/// encode_png, then an atomic write. Throws edi::engine::InputError if the path is unwritable.
void write_png(const std::string& path, const Image& image, PngCompression compression = PngCompression::fast);

}  // namespace edi::render
