#include "edi/render/canvas.hpp"

#include "edi/render/gl_context.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

namespace edi::render {
namespace {
void blend(unsigned char* p, Rgb8 c, double a) {
  for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(std::lround(p[k] * (1 - a) + c[static_cast<std::size_t>(k)] * a));
  p[3] = 255;
}
}  // namespace

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 color, double alpha) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(img.width, x1), y1 = std::min(img.height, y1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(img.pixel(x, y), color, alpha);
}

void fill_disc(Image& img, double cx, double cy, double r, Rgb8 color, double alpha) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x)
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r) blend(img.pixel(x, y), color, alpha);
}

struct Font::Impl {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->lib)) throw RenderError("cannot start FreeType");
  if (FT_New_Face(impl_->lib, path.c_str(), 0, &impl_->face))
    throw RenderError("cannot load the font " + path + "; expected Debian's fonts-dejavu-core");
}

Font::~Font() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->lib) FT_Done_FreeType(impl_->lib);
}

int Font::draw(Image& img, int x, int y, const std::string& text, int size_px, Rgb8 color) {
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(size_px));
  int pen = x;
  for (unsigned char ch : text) {  // ASCII and Latin-1 are enough for labels
    if (FT_Load_Char(impl_->face, ch, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot g = impl_->face->glyph;
    for (unsigned r = 0; r < g->bitmap.rows; ++r)
      for (unsigned c = 0; c < g->bitmap.width; ++c) {
        const int px = pen + g->bitmap_left + static_cast<int>(c), py = y - g->bitmap_top + static_cast<int>(r);
        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
        const double a = g->bitmap.buffer[r * static_cast<unsigned>(g->bitmap.pitch) + c] / 255.0;
        if (a > 0) blend(img.pixel(px, py), color, a);
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
  return pen - x;
}

}  // namespace edi::render
