// Per-seed disturbances: drawn from the seed, within their bounds, onto free floor.
#include "edi/engine/level_geometry.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::engine;

namespace {
Level coffee() { return load_level(test::source_path("levels/coffee_run.json")).level; }
}  // namespace

TEST_CASE("disturbances: the same seed gives the same world, another seed another", "[disturbances]") {
  const Level L = coffee();
  REQUIRE(L.disturbances.any());
  const Level a = disturbed(L, 7), b = disturbed(L, 7), c = disturbed(L, 8);
  for (std::size_t i = 0; i < L.people.size(); ++i) CHECK(a.people[i].at == b.people[i].at);
  bool differs = false;
  for (std::size_t i = 0; i < L.people.size(); ++i) differs = differs || a.people[i].at != c.people[i].at;
  CHECK(differs);
  CHECK(a.carts[0].center == b.carts[0].center);
  CHECK(a.zones[0].rect.x0 == b.zones[0].rect.x0);
}

TEST_CASE("disturbances: within their bounds, on free floor, over many seeds", "[disturbances]") {
  const Level L = coffee();
  const auto& d = L.disturbances;
  int moved = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Level D = disturbed(L, seed);
    INFO("seed " << seed);
    auto solid = cut_walls(D, [](const DoorDef&) { return true; });
    for (const auto& door : D.doors)
      if (door.state == DoorState::closed) solid.push_back(door_leaf(door));
    for (std::size_t i = 0; i < L.people.size(); ++i) {
      const auto& p = D.people[i];
      const Vec2 off = p.at - L.people[i].at;
      CHECK(std::abs(off.x()) <= d.people_m + 1e-12);
      CHECK(std::abs(off.y()) <= d.people_m + 1e-12);
      moved += off.norm() > 1e-9;
      for (const auto& w : solid) CHECK(distance_to_piece(p.at, w) > p.radius_m);
      for (std::size_t j = 0; j < i; ++j) CHECK((p.at - D.people[j].at).norm() > p.radius_m + D.people[j].radius_m);
      CHECK((p.at - D.robot.at).norm() > p.radius_m + D.robot.radius_m);
      for (std::size_t k = 0; k < p.path.size(); ++k)
        CHECK((p.path[k] - L.people[i].path[k]).norm() <= d.people_m * std::sqrt(2.0) + 1e-12);
    }
    const Vec2 cart = D.carts[0].center - L.carts[0].center;
    CHECK(std::abs(cart.x()) <= d.carts_m + 1e-12);
    CHECK(std::abs(cart.y()) <= d.carts_m + 1e-12);
    const Rect z = D.zones[0].rect, z0 = L.zones[0].rect;
    CHECK(std::abs(z.x0 - z0.x0) <= d.zones_m + 1e-12);
    CHECK(std::abs(z.x1 - z0.x1) <= d.zones_m + 1e-12);
    CHECK(z.x1 - z.x0 >= 0.2);
    // The map: every door within map_m of its place, plus what the global noise adds (5 cm, 4 sigma).
    const auto map = build_prior_map(L, seed);
    for (std::size_t k = 0; k < map.doors.size(); ++k)
      CHECK((map.doors[k].at - L.doors[k].at).norm() <= 0.3 + 4 * 0.05 * std::sqrt(2.0) + 0.1);
  }
  CHECK(moved > 100);  // most people moved in most seeds
}

TEST_CASE("disturbances: a level without them is left as it is", "[disturbances]") {
  const Level L = load_level(test::source_path("levels/room5.json")).level;
  REQUIRE_FALSE(L.disturbances.any());
  const Level D = disturbed(L, 3);
  for (std::size_t i = 0; i < L.furniture.size(); ++i) CHECK(D.furniture[i].center == L.furniture[i].center);
  CHECK(D.robot.at == L.robot.at);
}
