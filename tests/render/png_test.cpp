#include "edi/render/png.hpp"
#include "edi/engine/errors.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace edi::render;

TEST_CASE("png: an image survives encoding and decoding", "[png]") {
  Image img(37, 21);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = 128;
      p[3] = 255;
    }
  const std::string bytes = encode_png(img);
  CHECK(bytes.substr(1, 3) == "PNG");
  const Image back = decode_png(bytes);
  CHECK(back.width == 37);
  CHECK(back.height == 21);
  CHECK(back.rgba == img.rgba);
}

TEST_CASE("png: a truncated stream is an error, not a crash", "[png]") {
  const std::string bytes = encode_png(Image(8, 8));
  CHECK_THROWS_AS(decode_png(bytes.substr(0, bytes.size() / 2)), std::runtime_error);
  CHECK_THROWS_AS(decode_png("not a png"), std::runtime_error);
}

TEST_CASE("png: writing into a missing directory is an input error and leaves no file", "[png]") {
  const auto dir = std::filesystem::temp_directory_path() / "edi-png-test-missing";
  std::filesystem::remove_all(dir);
  CHECK_THROWS_AS(write_png((dir / "x.png").string(), Image(4, 4)), edi::engine::InputError);
  CHECK_FALSE(std::filesystem::exists(dir));
}

namespace {
// PNG frames are opaque: decoding gives alpha 255.
Image opaque(int w, int h) {
  Image img(w, h);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}
Image noise(int w, int h, std::uint32_t seed, int levels) {
  Image img(w, h);
  std::uint32_t s = seed;
  for (auto& b : img.rgba) {
    s = s * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>((s >> 24) % static_cast<std::uint32_t>(levels) * (255 / std::max(1, levels - 1)));
  }
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}
}  // namespace

TEST_CASE("png: both compressions decode (by libpng) to the image, whatever it holds", "[png]") {
  // Shapes that exercise the run writer: runs to the left, runs from the row above, literals,
  // single pixels and lines, a row wider than deflate's window (no runs from above there).
  std::vector<Image> images{opaque(1, 1), opaque(1, 40), opaque(40, 1), opaque(300, 200), opaque(10923, 3)};
  images.push_back(noise(97, 31, 1, 256));  // all literals
  images.push_back(noise(64, 64, 2, 2));    // short runs of two shades
  Image stripes(129, 77);                   // vertical stripes: the row above repeats, the left does not
  for (int y = 0; y < stripes.height; ++y)
    for (int x = 0; x < stripes.width; ++x) {
      auto* p = stripes.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 37);
      p[1] = static_cast<std::uint8_t>(x * 11);
      p[2] = static_cast<std::uint8_t>(x);
      p[3] = 255;
    }
  images.push_back(stripes);
  Image flat(520, 400);  // a floor with a few shapes, as a frame is
  for (int y = 0; y < flat.height; ++y)
    for (int x = 0; x < flat.width; ++x) {
      auto* p = flat.pixel(x, y);
      const bool wall = x < 12 || (y > 100 && y < 110), box = x > 200 && x < 260 && y > 250 && y < 300;
      p[0] = wall ? 40 : box ? 140 : 238;
      p[1] = wall ? 44 : box ? 100 : 236;
      p[2] = wall ? 52 : box ? 70 : 228;
      p[3] = 255;
    }
  images.push_back(flat);
  for (const auto& img : images)
    for (const auto how : {PngCompression::fast, PngCompression::small}) {
      INFO(img.width << " x " << img.height << (how == PngCompression::fast ? " fast" : " small"));
      const Image back = decode_png(encode_png(img, how));
      REQUIRE(back.width == img.width);
      REQUIRE(back.height == img.height);
      CHECK(back.rgba == img.rgba);
    }
  // Runs compress: the flat frame to under 1 % of its 832 kB of RGBA pixels.
  CHECK(encode_png(flat, PngCompression::fast).size() < 8320);
  // A frame written a band of rows at a time is the same file as written at once.
  for (const auto& img : images) {
    INFO(img.width << " x " << img.height);
    for (int band : {1, 7, 32}) {
      PngFrameWriter w(img);
      for (int y = 0; y < img.height; y += band) w.rows(y, std::min(img.height, y + band));
      CHECK(w.finish() == encode_png(img, PngCompression::fast));
    }
  }
  CHECK(encode_png(flat, PngCompression::small).size() <= encode_png(flat, PngCompression::fast).size());
}

TEST_CASE("png: frames written with a frame memory are the same files as with nothing kept, as their pixels change",
          "[png]") {
  // A frame with a panel from column 96: text-like noise in the panel, flat colour and a
  // moving box left of it. From frame to frame, changes that each reach the panel's stream
  // differently: a panel row itself, the row above an unchanged one, the pixel before the
  // panel, nothing at all, and a frame of another size.
  auto frame = [](int w, int h, int k) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        auto* p = img.pixel(x, y);
        const bool panel = x >= 96, box = !panel && x >= 10 + 3 * k && x < 40 + 3 * k && y > 20 && y < 50;
        const auto n = static_cast<std::uint8_t>((x * 73 + y * 151) % 7 == 0 ? (x * y) : 30);
        p[0] = panel ? n : box ? 200 : 238;
        p[1] = panel ? static_cast<std::uint8_t>(n / 2) : box ? 90 : 236;
        p[2] = panel ? 40 : 228;
        p[3] = 255;
      }
    return img;
  };
  PngFrameMemory memory(96);
  for (int k = 0; k < 7; ++k) {
    CAPTURE(k);
    Image img = frame(160, 90, k % 3);
    if (k == 2) img.pixel(120, 30)[0] ^= 0x55;  // one panel row changed
    if (k == 3) img.pixel(130, 44)[1] ^= 0x0f;  // the row above row 45, which is the same
    if (k == 4) img.pixel(95, 60)[2] ^= 0x33;   // the pixel before the panel on row 60
    if (k == 6) img = frame(150, 90, 1);        // another size: nothing kept applies
    for (int band : {32, 7}) {
      PngFrameWriter with(img, &memory);
      for (int y = 0; y < img.height; y += band) with.rows(y, std::min(img.height, y + band));
      const std::string bytes = with.finish();
      PngFrameMemory fresh(96);  // the same cut, nothing kept
      PngFrameWriter without(img, &fresh);
      without.rows(0, img.height);
      const bool same = bytes == without.finish();
      CHECK(same);
      const bool decodes = decode_png(bytes).rgba == img.rgba;
      CHECK(decodes);
    }
  }
}
