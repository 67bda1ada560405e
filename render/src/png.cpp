#include "edi/render/png.hpp"

#include "edi/engine/atomic_file.hpp"
#include "run_deflate.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <memory>
#include <vector>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

namespace edi::render {
namespace {

struct Reader {
  const std::string* bytes;
  std::size_t at = 0;
};
void on_read(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes->size()) png_error(png, "truncated stream");
  std::memcpy(out, r->bytes->data() + r->at, n);
  r->at += n;
}
// libpng is C: errors leave through its longjmp, never by unwinding C++ through it.
thread_local std::string g_png_error;
[[noreturn]] void on_error(png_structp png, png_const_charp msg) {
  g_png_error = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

}  // namespace

// Writing: the PNG container is four chunks around one zlib stream, and the stream is where
// the time goes. libpng compresses through zlib only, so the chunks are written here: a
// frame's stream by run_deflate.cpp (a quarter of libdeflate's fastest time on Edi's flat
// colours), a still's by libdeflate; reading, and checking what was written, is libpng's.
namespace {
void put_u32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}
void put_chunk(std::string& out, const char type[4], const std::uint8_t* data, std::size_t n) {
  put_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t at = out.size();
  out.append(type, 4);
  out.append(reinterpret_cast<const char*>(data), n);
  put_u32(out, libdeflate_crc32(0, out.data() + at, n + 4));
}
struct Compressor {
  libdeflate_compressor* c;
  ~Compressor() { libdeflate_free_compressor(c); }
};

// The PNG container round one zlib stream: signature, IHDR, IDAT, IEND.
std::string png_file(std::size_t w, std::size_t h, bool rgba, const std::uint8_t* z, std::size_t zn) {
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::uint8_t ihdr[13];
  for (int i = 0; i < 4; ++i)
    ihdr[i] = static_cast<std::uint8_t>(w >> (24 - 8 * i)), ihdr[4 + i] = static_cast<std::uint8_t>(h >> (24 - 8 * i));
  ihdr[8] = 8;  // 8-bit RGBA or RGB, deflate, adaptive filtering, no interlace
  ihdr[9] = rgba ? 6 : 2;
  ihdr[10] = 0;
  ihdr[11] = 0;
  ihdr[12] = 0;
  out.reserve(8 + 25 + zn + 12 + 12);
  put_chunk(out, "IHDR", ihdr, sizeof ihdr);
  put_chunk(out, "IDAT", z, zn);
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

// A thread's stream buffer, reused, and never cleared: a frame's bound is megabytes, of
// which a stream writes a few per cent, and memory never written is never faulted in.
struct StreamBuffer {
  std::unique_ptr<std::uint8_t[]> data;
  std::size_t size = 0;
  std::uint8_t* at_least(std::size_t n) {
    if (size < n) data.reset(new std::uint8_t[n]), size = n;  // uninitialised on purpose
    return data.get();
  }
};
thread_local StreamBuffer t_zlib;
}  // namespace

struct PngFrameMemory::Impl {
  detail::TailCache tails;
};
PngFrameMemory::PngFrameMemory(int from_x)
    : impl_(std::make_unique<Impl>(Impl{detail::TailCache(4 * static_cast<std::size_t>(std::max(0, from_x)))})) {}
PngFrameMemory::~PngFrameMemory() = default;

// A frame as it lies in memory, RGBA (opaque): the runs are read straight off it.
struct PngFrameWriter::Impl {
  const Image& image;
  detail::RunDeflate z;
  Impl(const Image& img, detail::TailCache* tails)
      : image(img),
        z(t_zlib.at_least(
              detail::RunDeflate::bound(4 * static_cast<std::size_t>(img.width), static_cast<std::size_t>(img.height))),
          4 * static_cast<std::size_t>(img.width), 4, tails, static_cast<std::size_t>(img.height)) {}
};

PngFrameWriter::PngFrameWriter(const Image& image, PngFrameMemory* memory) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error("png: empty image");
  impl_ = std::make_unique<Impl>(image, memory ? &memory->impl_->tails : nullptr);
}
PngFrameWriter::~PngFrameWriter() = default;

void PngFrameWriter::rows(int y0, int y1) {
  const Image& img = impl_->image;
  if (y1 > y0)
    impl_->z.rows(img.pixel(0, y0), 4 * static_cast<std::size_t>(img.width), static_cast<std::size_t>(y1 - y0));
}

std::string PngFrameWriter::finish() {
  const std::size_t zn = impl_->z.finish();
  return png_file(static_cast<std::size_t>(impl_->image.width), static_cast<std::size_t>(impl_->image.height), true,
                  t_zlib.data.get(), zn);
}

std::string encode_png(const Image& image, PngCompression compression) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error("png: empty image");
  if (compression == PngCompression::fast) {
    PngFrameWriter w(image);
    w.rows(0, image.height);
    return w.finish();
  }
  // A still: scanlines of a filter byte (0, none: flat colours compress well as they are)
  // and RGB, for libdeflate.
  const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  thread_local std::vector<std::uint8_t> raw;
  const std::size_t line = 1 + 3 * w;
  raw.resize(line * h);
  for (std::size_t y = 0; y < h; ++y) {
    std::uint8_t* o = &raw[y * line];
    *o++ = 0;
    const std::uint8_t* p = image.pixel(0, static_cast<int>(y));
    // RGBA to RGB four bytes at a time: each store's fourth byte is overwritten by the next.
    for (std::size_t x = 0; x + 1 < w; ++x, p += 4, o += 3) std::memcpy(o, p, 4);
    o[0] = p[0];
    o[1] = p[1];
    o[2] = p[2];
  }
  // One compressor per thread: allocating one costs more than a small image.
  thread_local std::unique_ptr<Compressor> comp;
  if (!comp) {
    libdeflate_compressor* c = libdeflate_alloc_compressor(6);
    if (!c) throw std::runtime_error("png: cannot allocate a compressor");
    comp.reset(new Compressor{c});
  }
  const std::size_t bound = libdeflate_zlib_compress_bound(comp->c, raw.size());
  const std::size_t zn = libdeflate_zlib_compress(comp->c, raw.data(), raw.size(), t_zlib.at_least(bound), bound);
  if (zn == 0) throw std::runtime_error("png: compression failed");
  return png_file(w, h, false, t_zlib.data.get(), zn);
}

Image decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw std::runtime_error("png: not a PNG stream");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_error, on_warning);
  png_infop info = png_create_info_struct(png);
  Reader reader{&bytes};
  Image img;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("png: " + g_png_error);
  }
  {
    png_set_read_fn(png, &reader, on_read);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    img = Image(static_cast<int>(png_get_image_width(png, info)), static_cast<int>(png_get_image_height(png, info)));
    for (int y = 0; y < img.height; ++y) png_read_row(png, img.pixel(0, y), nullptr);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

void write_png(const std::string& path, const Image& image, PngCompression compression) {
  engine::write_file_atomic(path, encode_png(image, compression));
}

}  // namespace edi::render
