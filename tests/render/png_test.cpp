#include "edi/engine/errors.hpp"
#include "edi/render/png.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace edi::render;

TEST_CASE("png: an image survives encoding and decoding", "[png]") {
  Image img(37, 21);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7), p[1] = static_cast<std::uint8_t>(y * 11), p[2] = 128, p[3] = 255;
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
