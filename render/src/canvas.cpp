#include "edi/render/canvas.hpp"

#include "edi/render/gl_context.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

namespace edi::render {
namespace {
// One pixel, `w` of 256 of the colour (fixed point: exact for 0 and 256).
void blend_w(unsigned char* p, Rgb8 c, int w) {
  const int keep = 256 - w;
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<unsigned char>((p[k] * keep + c[static_cast<std::size_t>(k)] * w) >> 8);
  p[3] = 255;
}

// The rows and columns a fill may touch: the clip box within the image.
Box clipped(const Image& img, const Box& clip) {
  return {std::max(0, clip.x0), std::max(0, clip.y0), std::min(img.width, clip.x1), std::min(img.height, clip.y1)};
}
// A row's span [x0, x1] in one colour, `w` of 256 (fixed point: exact for 0 and 1). Opaque:
// the first pixel written, then copied over the rest in doubling blocks. Blended: all four
// bytes of a pixel by one rule (the alpha byte's colour is 255, so it stays 255), which the
// compiler turns into vector arithmetic.
void span(Image& img, int y, int x0, int x1, Rgb8 color, int w) {
  if (x1 < x0) return;
  unsigned char* q = img.pixel(0, y) + 4 * static_cast<std::ptrdiff_t>(x0);
  const std::size_t n = 4 * static_cast<std::size_t>(x1 - x0 + 1);
  if (w >= 256) {
    const unsigned char px[4] = {color[0], color[1], color[2], 255};
    std::memcpy(q, px, 4);
    for (std::size_t done = 4; done < n; done *= 2) std::memcpy(q + done, q, std::min(done, n - done));
    return;
  }
  const auto uw = static_cast<unsigned>(w), keep = 256 - uw;
  const unsigned add[4] = {color[0] * uw, color[1] * uw, color[2] * uw, 255u * uw};
  for (std::size_t i = 0; i < n; i += 4)
    for (std::size_t k = 0; k < 4; ++k) q[i + k] = static_cast<unsigned char>((q[i + k] * keep + add[k]) >> 8);
}
int weight(double alpha) { return static_cast<int>(std::clamp(alpha, 0.0, 1.0) * 256 + 0.5); }
}  // namespace

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 color, double alpha) {
  const Box c = clipped(img, {x0, y0, x1, y1});
  const int w = weight(alpha);
  for (int y = c.y0; y < c.y1; ++y) span(img, y, c.x0, c.x1 - 1, color, w);
}

void fill_disc(Image& img, double cx, double cy, double r, Rgb8 color, double alpha, const Box& clip) {
  const Box c = clipped(img, clip);
  const int w = weight(alpha);
  const int y0 = std::max(c.y0, static_cast<int>(std::ceil(cy - r - 0.5)));
  const int y1 = std::min(c.y1 - 1, static_cast<int>(std::floor(cy + r - 0.5)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = y + 0.5 - cy, h2 = r * r - dy * dy;
    if (h2 < 0) continue;
    const double half = std::sqrt(h2);
    const int x0 = std::max(c.x0, static_cast<int>(std::ceil(cx - half - 0.5)));
    const int x1 = std::min(c.x1 - 1, static_cast<int>(std::floor(cx + half - 0.5)));
    if (x0 <= x1) span(img, y, x0, x1, color, w);
  }
}

void draw_line(Image& img, const Vec2& a, const Vec2& b, Rgb8 color, double alpha, const Box& clip) {
  const Box c = clipped(img, clip);
  const int w = weight(alpha);
  const int n = static_cast<int>(std::ceil(std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y()))));
  if (n > 100000) return;  // far off the picture: nothing of it is drawn at any scale a frame has
  // The steps whose row can lie in the clip box: the row is monotonic in k, so those steps
  // are one interval; found with two steps to spare, and each step still checked (a frame
  // is painted a band of rows at a time, and a long line crosses many bands).
  int k0 = 0, k1 = n;
  const double dy = b.y() - a.y();
  if (n > 0 && dy != 0) {
    const double ka = (c.y0 - a.y()) / dy * n, kb = (c.y1 - a.y()) / dy * n;
    k0 = std::max(0, static_cast<int>(std::floor(std::min(ka, kb))) - 2);
    k1 = std::min(n, static_cast<int>(std::ceil(std::max(ka, kb))) + 2);
  }
  for (int k = k0; k <= k1; ++k) {
    const Vec2 p = n == 0 ? a : a + (b - a) * (static_cast<double>(k) / n);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x >= c.x0 && y >= c.y0 && x < c.x1 && y < c.y1) blend_w(img.pixel(x, y), color, w);
  }
}

void fill_convex(Image& img, const Vec2* v, int n, Rgb8 color, double alpha, const Box& clip) {
  if (n < 3) return;
  // Row by row: where the row's centre line crosses the edges bounds the span of pixel
  // centres inside. Edge by edge, each over the rows it crosses (a cone of twenty edges
  // crosses each row at two), with the crossing computed as the same expression.
  const Box c = clipped(img, clip);
  double top = v[0].y(), bottom = v[0].y();
  for (int i = 1; i < n; ++i) top = std::min(top, v[i].y()), bottom = std::max(bottom, v[i].y());
  const int y0 = std::max(c.y0, static_cast<int>(std::ceil(top - 0.5)));
  const int y1 = std::min(c.y1 - 1, static_cast<int>(std::floor(bottom - 0.5)));
  if (y1 < y0) return;
  const int w = weight(alpha);
  thread_local std::vector<std::pair<double, double>> rows;
  rows.assign(static_cast<std::size_t>(y1 - y0 + 1), {1e300, -1e300});
  for (int e = 0; e < n; ++e) {
    const Vec2& p = v[e];
    const Vec2& q = v[e + 1 == n ? 0 : e + 1];
    // The rows whose centre y + 0.5 lies in [min(p.y, q.y), max(p.y, q.y)].
    const double ey0 = std::min(p.y(), q.y()), ey1 = std::max(p.y(), q.y());
    const int r0 = std::max(y0, static_cast<int>(std::ceil(ey0 - 0.5)) - 1);
    const int r1 = std::min(y1, static_cast<int>(std::floor(ey1 - 0.5)) + 1);
    for (int y = r0; y <= r1; ++y) {
      const double yc = y + 0.5;
      if (!((p.y() <= yc && q.y() >= yc) || (q.y() <= yc && p.y() >= yc))) continue;
      const double x =
          p.y() == q.y() ? std::min(p.x(), q.x()) : p.x() + (yc - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
      const double x_other = p.y() == q.y() ? std::max(p.x(), q.x()) : x;
      auto& [lo, hi] = rows[static_cast<std::size_t>(y - y0)];
      lo = std::min(lo, x);
      hi = std::max(hi, x_other);
    }
  }
  for (int y = y0; y <= y1; ++y) {
    const auto [lo, hi] = rows[static_cast<std::size_t>(y - y0)];
    const int x0 = std::max(c.x0, static_cast<int>(std::ceil(lo - 0.5)));
    const int x1 = std::min(c.x1 - 1, static_cast<int>(std::floor(hi - 0.5)));
    if (x0 <= x1) span(img, y, x0, x1, color, w);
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
  // Per size, the 256 glyphs as they are first asked for.
  std::map<int, std::array<std::unique_ptr<Glyph>, 256>> cache;
  const Glyph& glyph(int size, unsigned char ch) {
    auto& slot = cache[size][ch];
    if (slot) return *slot;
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
    slot = std::make_unique<Glyph>(std::move(g));
    return *slot;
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

int Font::draw(Image& img, int x, int y, const std::string& text, int size_px, Rgb8 color, int row0, int row1) {
  row0 = std::max(row0, 0);
  row1 = std::min(row1, img.height);
  int pen = x;
  for (unsigned char ch : text) {  // ASCII and Latin-1 are enough for labels
    const Impl::Glyph& g = impl_->glyph(size_px, ch);
    // The glyph's box clipped to the image once, then its coverage as weights of 256.
    const int c0 = std::max(0, -(pen + g.left)), c1 = std::min(g.width, img.width - (pen + g.left));
    const int r0 = std::max(0, row0 - (y - g.top)), r1 = std::min(g.rows, row1 - (y - g.top));
    for (int r = r0; r < r1; ++r) {
      const unsigned char* cov = g.coverage.data() + static_cast<std::size_t>(r * g.width);
      unsigned char* row = img.pixel(0, y - g.top + r);
      for (int c = c0; c < c1; ++c)
        if (const int a = cov[c]) blend_w(row + 4 * static_cast<std::ptrdiff_t>(pen + g.left + c), color, a + (a >> 7));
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
