// The robot's prior map: per-object map keys and seeded global noise.
#include "edi/engine/prior_map.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::engine;

TEST_CASE("prior map: offsets, rotations, unknown objects and believed door states", "[map]") {
  const Level L = load_level(test::source_path("levels/corridor_follow.json")).level;
  const auto map = build_prior_map(L, 1);
  // The corridor's long walls are 0.5 m up and 5 deg askew in the map.
  REQUIRE(map.walls.size() == 4);
  const auto& w = map.walls[0];
  CHECK(rad_to_deg(std::atan2(w.b.y() - w.a.y(), w.b.x() - w.a.x())) == Approx(5).margin(1e-9));
  CHECK((w.a + w.b).y() / 2 == Approx(2.5).margin(1e-9));

  const Level C = load_level(test::source_path("levels/coffee_run.json")).level;
  const auto cm = build_prior_map(C, 1);
  const edi::MapDoor* main_door = nullptr;
  for (const auto& d : cm.doors)
    if (d.id == "Door-Main") main_door = &d;
  REQUIRE(main_door);
  CHECK(main_door->state == edi::DoorState::open);  // closed in truth
  // Furniture is in the map only when the level says so; the tables are not.
  CHECK(cm.furniture.size() == 4);
}

TEST_CASE("prior map: global noise is seeded: same seed same map, other seed other map", "[map]") {
  const Level C = load_level(test::source_path("levels/coffee_run.json")).level;
  const auto a = build_prior_map(C, 1), b = build_prior_map(C, 1), c = build_prior_map(C, 2);
  // Segment 4 is the corridor's south wall, from (0, 7).
  CHECK(a.walls[4].a == b.walls[4].a);
  CHECK(a.walls[4].a != c.walls[4].a);
  CHECK((a.walls[4].a - Vec2(0, 7)).norm() > 1e-6);
  CHECK((a.walls[4].a - Vec2(0, 7)).norm() < 0.5);
}

TEST_CASE("prior map: a door at an unknown position is only known by its wall", "[map]") {
  std::string j =
      test::room_json(10, 6, 2, 3, 0, "", R"("doors": [{"id": "D", "at": [7, 6], "map": {"position": "unknown"}}])");
  const auto map = build_prior_map(test::level_from_json(j), 1);
  REQUIRE(map.doors.size() == 1);
  CHECK_FALSE(map.doors[0].position_known);
  CHECK(map.doors[0].at.x() == Approx(5.0));  // the middle of its wall, not its true place
}
