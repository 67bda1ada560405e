// The executive: the first plan, the wait when there is no way, and where a step heads.
#include "edi/behaviors/executive.hpp"
#include "edi/behaviors/rule_set.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace edi;
using namespace edi::behaviors;

namespace {

// Two rooms side by side, A and B, and one door between them.
MindSetup two_rooms(DoorState door_state) {
  MindSetup s;
  s.map.size = {10, 5};
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.map.places.push_back({"B", PlaceKind::room, {5, 0, 10, 5}, 0});
  MapDoor d;
  d.id = "D";
  d.at = {5, 2.5};
  d.wall_angle_rad = std::numbers::pi / 2;
  d.state = door_state;
  d.connects = {"A", "B"};
  s.map.doors.push_back(d);
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "B";
  s.belief.pose = {2, 2, 0};
  return s;
}

}  // namespace

TEST_CASE("executive: a plan through the open door, and with none STILL and the no-way event, and again 20 s on",
          "[mind][executive]") {
  const ControlSpace space = ControlSpace::from_file(default_rules_dir() + "/terms.rules");
  {
    const MindSetup s = two_rooms(DoorState::open);
    Executive e(s, default_rules_dir(), true);
    std::vector<MindEvent> events;
    const std::string text = e.start(events);
    CHECK(events.empty());
    CHECK(text.find("CROSS(D)") != std::string::npos);
    const Plan* leg = e.current_leg(false);
    REQUIRE(leg);
    CHECK(leg->doors() == std::vector<std::string>{"D"});
    // The crossing's step heads a metre into the room it leads to, abreast of the door.
    const Descriptors descriptors(s.map);
    int crossings = 0;
    for (const auto& step : leg->steps)
      if (step.door == "D") {
        ++crossings;
        CHECK(e.step_target(step, {0, 0}, descriptors).isApprox(Vec2(6, 2.5)));
      }
    CHECK(crossings == 1);
  }
  {
    const MindSetup s = two_rooms(DoorState::closed);
    Executive e(s, default_rules_dir(), true);
    std::vector<MindEvent> events;
    CHECK(e.start(events) == "IF 1 THEN STILL\n");
    REQUIRE(events.size() == 1);
    CHECK(events[0].kind == MindEvent::Kind::no_way);
    CHECK_FALSE(e.current_leg(false));
    const Descriptors descriptors(s.map);
    const PlanBlend blend(space);
    auto at = [&](double t) {
      return Executive::Inputs{t, {2, 2}, descriptors, blend, false, false, [](const std::string&) { return 0.0; }};
    };
    CHECK_FALSE(e.monitor(at(19.9), events));
    CHECK(events.size() == 1);
    CHECK(e.monitor(at(20.0), events) == "IF 1 THEN STILL\n");  // looked again: the door is still shut
    CHECK(events.size() == 2);
  }
  {
    // A hand-written plan: no planner, nothing watched.
    const MindSetup s = two_rooms(DoorState::open);
    const Executive e(s, default_rules_dir(), false);
    CHECK_FALSE(e.planning());
    CHECK_FALSE(e.current_leg(false));
  }
}
