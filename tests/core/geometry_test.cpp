// The core's small geometry helpers.
#include "edi/core/files.hpp"
#include "edi/core/geometry.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace edi;

TEST_CASE("geometry: unit vectors, left normals and a turned box's corners", "[core][geometry]") {
  CHECK(unit(0).isApprox(Vec2(1, 0)));
  CHECK(unit(std::numbers::pi / 2).isApprox(Vec2(0, 1), 1e-12));
  CHECK(left_normal({2, 0}) == Vec2(0, 2));
  CHECK(left_normal(unit(0.3)).dot(unit(0.3)) == Approx(0).margin(1e-15));
  const auto c = box_corners({1, 1}, {2, 4}, 0);
  CHECK(c[0] == Vec2(0, -1));
  CHECK(c[2] == Vec2(2, 3));
  const auto t = box_corners({0, 0}, {2, 4}, std::numbers::pi / 2);  // turned a quarter: 4 wide, 2 high
  CHECK(t[0].isApprox(Vec2(2, -1)));
  CHECK(t[2].isApprox(Vec2(-2, 1)));
}

TEST_CASE("files: a whole file is read as it is, and a missing one is nothing", "[core][files]") {
  CHECK(read_file(EDI_SOURCE_DIR "/levels/level.schema.json").value_or("").find("\"$schema\"") != std::string::npos);
  CHECK_FALSE(read_file(EDI_SOURCE_DIR "/no/such/file"));
}
