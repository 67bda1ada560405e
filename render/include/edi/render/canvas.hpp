#pragma once
// Drawing on an Image on the CPU, for what sits over the GL scene: text (FreeType, DejaVu
// Sans from fonts-dejavu-core), filled rectangles and dots with alpha.

#include "edi/core/geometry.hpp"
#include "edi/render/layout.hpp"
#include "edi/render/png.hpp"

#include <array>
#include <limits>
#include <memory>
#include <string>

namespace edi::render {

using Rgb8 = std::array<unsigned char, 3>;

/// Everywhere: what a fill is clipped to when it is given no other box (the image still clips).
inline constexpr Box kNoClip{-(1 << 29), -(1 << 29), 1 << 29, 1 << 29};

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 color, double alpha = 1.0);
/// The pixels whose centres lie inside the disc.
void fill_disc(Image& img, double cx, double cy, double r, Rgb8 color, double alpha = 1.0, const Box& clip = kNoClip);
/// A 1-px line, blended.
void draw_line(Image& img, const Vec2& a, const Vec2& b, Rgb8 color, double alpha = 1.0, const Box& clip = kNoClip);
/// The pixels whose centres lie inside the convex polygon (corners in pixels, either
/// winding), each blended once.
void fill_convex(Image& img, const Vec2* corners, int n, Rgb8 color, double alpha = 1.0, const Box& clip = kNoClip);

class Font {
public:
  /// Throws RenderError if the font cannot be loaded.
  explicit Font(const std::string& path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
  /// Draws `text` with its baseline at y, starting at x, on rows [row0, row1) only; returns
  /// the advance in pixels.
  int draw(Image& img, int x, int y, const std::string& text, int size_px, Rgb8 color, int row0 = 0,
           int row1 = std::numeric_limits<int>::max());
  /// How far `text` reaches from its pen position: the ink left of the pen (<= 0), the
  /// width right of it, and the rows above and below the baseline. Every pixel draw()
  /// touches lies within it.
  struct Extent {
    int left = 0, width = 0, ascent = 0, descent = 0;
  };
  [[nodiscard]] Extent extent(const std::string& text, int size_px);
  /// The longest prefix of `text` that fits `width_px`, ending in "..." when cut.
  [[nodiscard]] std::string fit(const std::string& text, int size_px, int width_px);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace edi::render
