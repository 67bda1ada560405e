// Doors: an open door is a gap, a closed one a solid leaf; timed events switch them.
#include "edi/engine/sonar.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace edi;
using namespace edi::engine;

namespace {
// A 10 x 6 room split at x = 5 by a wall with a door that closes at 1 s and opens at 2 s.
Level split_room_with_events() {
  std::string j = test::room_json(
      10, 6, 2, 3, 0,
      R"("sonar": {"layout": [{"angle_deg": 0}], "noise_m": 0, "noise_rel": 0, "cone_deg": 10, "range_m": 9})",
      R"("places": [{"id": "West", "kind": "room", "rect": [0, 0, 5, 6]},
                                                {"id": "East", "kind": "room", "rect": [5, 0, 10, 6]}],
                                     "doors": [{"id": "D", "at": [5, 3], "width": 1.2,
                                                "events": [{"at_s": 1, "state": "closed"}, {"at_s": 2, "state": "open"}]}])");
  j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[5, 0], [5, 6]]})");
  return test::level_from_json(j);
}
double range_ahead(World& w) {
  return fire_sonar_ring(w, w.sonars.get(w.robot()), w.bodies.get(w.robot()).body, 0.25).at(0).range_m;
}
}  // namespace

TEST_CASE("doors: the loader derives what a door connects from the places on each side", "[doors]") {
  const Level L = split_room_with_events();
  REQUIRE(L.doors.size() == 1);
  auto connects = L.doors[0].connects;
  std::sort(connects.begin(), connects.end());
  CHECK(connects == std::vector<std::string>{"East", "West"});
}

TEST_CASE("doors: a door event closes and reopens the leaf at its time", "[doors]") {
  World w(split_room_with_events(), {1, false});
  test::drive_for(w, 0.5, 0, 0);
  CHECK(w.door("D")->state == DoorState::open);
  CHECK(range_ahead(w) > 7.0);  // through the gap to the far wall

  test::drive_for(w, 1.0, 0, 0);  // t = 1.5
  CHECK(w.door("D")->state == DoorState::closed);
  CHECK(range_ahead(w) == Approx(5 - 0.045 - 2.25).margin(0.01));

  test::drive_for(w, 1.0, 0, 0);  // t = 2.5
  CHECK(w.door("D")->state == DoorState::open);
  CHECK(range_ahead(w) > 7.0);

  REQUIRE(w.events().size() == 2);
  CHECK(w.events()[0].what == "door D closed");
  CHECK(w.events()[0].t_s == Approx(1.0).margin(1.0 / 60));
  CHECK(w.events()[1].what == "door D opened");
}

TEST_CASE("doors: a closed door stops the robot and an open one lets it through", "[doors]") {
  auto cross = [](const std::string& state) {
    std::string j = test::room_json(10, 6, 3.5, 3, 0, "",
                                    R"("doors": [{"id": "D", "at": [5, 3], "width": 1.2, "state": ")" + state + "\"}]");
    j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[5, 0], [5, 6]]})");
    World w(test::level_from_json(j), {1, false});
    test::drive_for(w, 8, 0.4, 0);
    return w.robot_pose().x_m;
  };
  CHECK(cross("open") > 6.0);
  CHECK(cross("closed") < 5.0);
}
