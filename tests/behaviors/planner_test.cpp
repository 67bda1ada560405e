// The goal-regression planner on small topologies.
#include "edi/behaviors/planner.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

namespace {
// Fig. 9: from Corr-2, along it to the junction with Corr-1, along Corr-1 to Door-5, into Room-5.
//
//            Room-5          (10..16, 10..14), its door on Corr-1's wall at (10, 12)
//   Corr-1 | |               (8..10, 0..14)
//   =======+-+               Corr-2 (0..10, 0..2), overlapping Corr-1 at the junction
PriorMap fig9() {
  PriorMap m;
  m.places.push_back({"Corr-2", PlaceKind::corridor, {0, 0, 10, 2}, 0});
  m.places.push_back({"Corr-1", PlaceKind::corridor, {8, 0, 10, 14}, 0});
  m.places.push_back({"Room-5", PlaceKind::room, {10, 10, 16, 14}, 0});
  m.places.push_back({"Room-4", PlaceKind::room, {10, 4, 16, 8}, 0});
  m.walls.push_back({{10, 0}, {10, 14}, 0.15});
  m.walls.push_back({{10, 9}, {16, 9}, 0.15});
  m.doors.push_back({"Door-5", {10, 12}, 0.9, 0, DoorState::open, true, {"Corr-1", "Room-5"}});
  m.doors.push_back({"Door-4", {10, 6}, 0.9, 0, DoorState::open, true, {"Corr-1", "Room-4"}});
  return m;
}
std::vector<std::string> behaviors_of(const std::vector<PlanStep>& steps) {
  std::vector<std::string> out;
  for (const auto& s : steps) out.push_back(s.behavior);
  return out;
}
}  // namespace

TEST_CASE("planner: the plan for Fig. 9's map has the structure of Fig. 9", "[planner]") {
  const TopologicalMap t(fig9());
  const auto steps = plan_route(t, {2, 1}, "Room-5");
  CHECK(behaviors_of(steps) == std::vector<std::string>{"STILL", "REACH(Room-5)", "CROSS(Door-5)", "FOLLOW(Corr-1)", "FOLLOW(Corr-2)"});
  // Triangle table: each context is the step's precondition and not the next step's.
  CHECK(steps[2].context == "near(Door-5) AND NOT in(Room-5)");
  CHECK(steps[3].context == "in(Corr-1) AND NOT near(Door-5)");
  CHECK(steps[4].context == "in(Corr-2) AND NOT in(Corr-1)");
  const std::string text = "IF obstacle THEN KEEP-OFF\n" + plan_text(steps);
  CHECK_THAT(text, Catch::Contains("IF NOT obstacle AND (near(Door-5) AND NOT in(Room-5)) THEN CROSS(Door-5)\n"));
}

TEST_CASE("planner: a blocked route yields a different plan, and no route no plan", "[planner]") {
  PriorMap m = fig9();
  // A second way into Room-5, from Room-4.
  m.doors.push_back({"Door-45", {13, 9}, 0.9, 0, DoorState::open, true, {"Room-4", "Room-5"}});
  TopologicalMap t(m);
  t.set_door_state("Door-5", DoorState::closed);
  const auto steps = plan_route(t, {2, 1}, "Room-5");
  CHECK(behaviors_of(steps) ==
        std::vector<std::string>{"STILL", "REACH(Room-5)", "CROSS(Door-45)", "REACH(Door-45)", "CROSS(Door-4)", "FOLLOW(Corr-1)", "FOLLOW(Corr-2)"});
  t.set_door_state("Door-45", DoorState::closed);
  CHECK_THROWS_AS(plan_route(t, {2, 1}, "Room-5"), NoPlan);
  CHECK_THROWS_WITH(plan_route(t, {2, 1}, "Room-9"), Catch::Contains("no place 'Room-9'"));
}

TEST_CASE("planner: fetch is there, wait, and back", "[planner]") {
  PriorMap m = fig9();
  m.places.push_back({"Bar", PlaceKind::spot, {14, 11, 15, 12}, 0});
  m.places.push_back({"Desk", PlaceKind::spot, {1, 0.5, 2, 1.5}, 0});
  TaskSpec task;
  task.kind = TaskSpec::Kind::fetch;
  task.pickup = "Bar";
  task.deliver = "Desk";
  const std::string plan = make_plan(m, {1.5, 1, 0}, task);
  CHECK_THAT(plan, Catch::Contains("fetching AND (near(Door-5) AND NOT in(Room-5)) THEN CROSS(Door-5)"));
  CHECK_THAT(plan, Catch::Contains("IF waiting THEN STILL"));
  CHECK_THAT(plan, Catch::Contains("delivering AND (near(Door-5) AND NOT in(Corr-1)) THEN CROSS(Door-5)"));
  CHECK_THAT(plan, Catch::Contains("delivering AND (in(Room-5) AND NOT near(Door-5)) THEN REACH(Door-5)"));
}
