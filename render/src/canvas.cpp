#include "edi/render/canvas.hpp"

#include "edi/render/gl_context.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace edi::render {
namespace {
void blend(unsigned char* p, Rgb8 c, double a) {
  const int w = static_cast<int>(a * 256 + 0.5), keep = 256 - w;  // fixed point: exact for 0 and 1
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<unsigned char>((p[k] * keep + c[static_cast<std::size_t>(k)] * w) >> 8);
  p[3] = 255;
}
}  // namespace

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 color, double alpha) {
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(img.width, x1);
  y1 = std::min(img.height, y1);
  for (int y = y0; y < y1; ++y) {
    unsigned char* p = img.pixel(x0, y);
    if (alpha >= 1.0) {
      for (int x = x0; x < x1; ++x, p += 4) {
        p[0] = color[0];
        p[1] = color[1];
        p[2] = color[2];
        p[3] = 255;
      }
    } else {
      for (int x = x0; x < x1; ++x, p += 4) blend(p, color, alpha);
    }
  }
}

void fill_disc(Image& img, double cx, double cy, double r, Rgb8 color, double alpha) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x)
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r) blend(img.pixel(x, y), color, alpha);
}

void draw_line(Image& img, const Vec2& a, const Vec2& b, Rgb8 color, double alpha) {
  const int n = static_cast<int>(std::ceil(std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y()))));
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = n == 0 ? a : a + (b - a) * (static_cast<double>(k) / n);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x >= 0 && y >= 0 && x < img.width && y < img.height) blend(img.pixel(x, y), color, alpha);
  }
}

void fill_triangle(Image& img, const Vec2& a, const Vec2& b, const Vec2& c, Rgb8 color, double alpha) {
  // Row by row: where the row's centre line crosses the edges bounds the span of pixel
  // centres inside.
  const Vec2 v[3] = {a, b, c};
  const double top = std::min({a.y(), b.y(), c.y()}), bottom = std::max({a.y(), b.y(), c.y()});
  const int y0 = std::max(0, static_cast<int>(std::ceil(top - 0.5))),
            y1 = std::min(img.height - 1, static_cast<int>(std::floor(bottom - 0.5)));
  const int w = static_cast<int>(alpha * 256 + 0.5), keep = 256 - w;
  for (int y = y0; y <= y1; ++y) {
    const double yc = y + 0.5;
    double lo = 1e300, hi = -1e300;
    for (int e = 0; e < 3; ++e) {
      const Vec2& p = v[e];
      const Vec2& q = v[(e + 1) % 3];
      if ((p.y() <= yc && q.y() >= yc) || (q.y() <= yc && p.y() >= yc)) {
        const double x =
            p.y() == q.y() ? std::min(p.x(), q.x()) : p.x() + (yc - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
        const double x_other = p.y() == q.y() ? std::max(p.x(), q.x()) : x;
        lo = std::min(lo, x);
        hi = std::max(hi, x_other);
      }
    }
    const int x0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5))),
              x1 = std::min(img.width - 1, static_cast<int>(std::floor(hi - 0.5)));
    unsigned char* px = img.pixel(0, y);
    for (int x = x0; x <= x1; ++x) {
      unsigned char* q = px + 4 * x;
      for (int k = 0; k < 3; ++k)
        q[k] = static_cast<unsigned char>((q[k] * keep + color[static_cast<std::size_t>(k)] * w) >> 8);
      q[3] = 255;
    }
  }
}

struct Font::Impl {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  // Rendered glyphs by (size, character): a frame draws the same few labels every time.
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;
    std::vector<unsigned char> coverage;
  };
  std::map<std::pair<int, unsigned char>, Glyph> cache;
  const Glyph& glyph(int size, unsigned char ch) {
    auto it = cache.find({size, ch});
    if (it != cache.end()) return it->second;
    Glyph g;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size));
    if (!FT_Load_Char(face, ch, FT_LOAD_RENDER)) {
      const FT_GlyphSlot s = face->glyph;
      g.left = s->bitmap_left;
      g.top = s->bitmap_top;
      g.width = static_cast<int>(s->bitmap.width);
      g.rows = static_cast<int>(s->bitmap.rows);
      g.advance = static_cast<int>(s->advance.x >> 6);
      for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.width; ++c) g.coverage.push_back(s->bitmap.buffer[r * s->bitmap.pitch + c]);
    }
    return cache.emplace(std::make_pair(size, ch), std::move(g)).first->second;
  }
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
  int pen = x;
  for (unsigned char ch : text) {  // ASCII and Latin-1 are enough for labels
    const Impl::Glyph& g = impl_->glyph(size_px, ch);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) {
        const int px = pen + g.left + c, py = y - g.top + r;
        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
        const unsigned char a = g.coverage[static_cast<std::size_t>(r * g.width + c)];
        if (a > 0) blend(img.pixel(px, py), color, a / 255.0);
      }
    pen += g.advance;
  }
  return pen - x;
}

Font::Extent Font::extent(const std::string& text, int size_px) {
  Extent e;
  int pen = 0, right = 0;
  for (unsigned char ch : text) {
    const Impl::Glyph& g = impl_->glyph(size_px, ch);
    if (g.rows > 0 && g.width > 0) {
      e.left = std::min(e.left, pen + g.left);
      right = std::max(right, pen + g.left + g.width);
      e.ascent = std::max(e.ascent, g.top);
      e.descent = std::max(e.descent, g.rows - g.top);
    }
    pen += g.advance;
  }
  e.width = std::max(pen, right);
  return e;
}

std::string Font::fit(const std::string& text, int size_px, int width_px) {
  if (extent(text, size_px).width <= width_px) return text;
  std::string cut = text;
  while (!cut.empty() && extent(cut + "...", size_px).width > width_px) cut.pop_back();
  return cut + "...";
}

}  // namespace edi::render
