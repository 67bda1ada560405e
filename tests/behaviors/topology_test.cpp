// The topological map: places as nodes, doors and open boundaries as edges; the ways the
// planner finds over it avoid doors believed closed.
#include "edi/behaviors/topology.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/planner.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <tuple>

using namespace edi;
using namespace edi::behaviors;

namespace {
// The doors of the planner's way from `from` to the place `to`.
std::vector<std::string> doors_of(const PriorMap& m, const TopologicalMap& t, Vec2 from, const std::string& to) {
  static const Planner planner = Planner::from_dir(default_rules_dir());
  return planner.plan(m, t, from, goal_of(to)).doors();
}
PriorMap coffee_map() {
  const auto L = engine::load_level(test::source_path("levels/coffee_run.json")).level;
  return engine::build_prior_map(L, 1);
}
}  // namespace

TEST_CASE("topology: the coffee office as the robot's map has it", "[topology]") {
  const TopologicalMap t(coffee_map());
  CHECK(t.area_of(t.node("Desk")) == t.node("Office"));
  CHECK(t.area_of(t.node("Bar")) == t.node("Cafeteria"));
  // Office - Corr-1 - Cafeteria (main door, believed open), Corr-1 - Library - Cafeteria.
  int doors = 0;
  for (const auto& e : t.edges()) doors += !e.door.empty();
  CHECK(doors == 4);
  CHECK(t.edges().size() == 4);  // no direct connection: every shared boundary is walled
}

TEST_CASE("topology: the shortest way uses the main door while the map believes it open", "[topology]") {
  const PriorMap m = coffee_map();
  const TopologicalMap t(m);
  CHECK(doors_of(m, t, m.place("Desk")->rect.center(), "Bar") == std::vector<std::string>{"Door-Office", "Door-Main"});
}

TEST_CASE("topology: a door found closed sends the way through the library", "[topology]") {
  const PriorMap m = coffee_map();
  TopologicalMap t(m);
  t.set_door_state("Door-Main", DoorState::closed);
  const Vec2 desk = m.place("Desk")->rect.center();
  CHECK(doors_of(m, t, desk, "Bar") == std::vector<std::string>{"Door-Office", "Door-Library", "Door-Side"});
  t.set_door_state("Door-Side", DoorState::closed);
  CHECK_THROWS_AS(doors_of(m, t, desk, "Bar"), NoPlan);  // nothing reaches the bar
}

TEST_CASE("topology: areas that overlap or share an unwalled boundary connect directly", "[topology]") {
  PriorMap m;
  m.places.push_back({"Corr-A", PlaceKind::corridor, {0, 0, 8, 2}, 0});
  m.places.push_back({"Corr-B", PlaceKind::corridor, {7, 0, 9, 12}, 0});  // an L: they overlap
  m.places.push_back({"Hall", PlaceKind::room, {9, 4, 15, 10}, 0});       // touches Corr-B only, no wall
  m.places.push_back({"Closet", PlaceKind::room, {0, 2, 4, 5}, 0});       // touches Corr-A behind a wall
  m.walls.push_back({{0, 2}, {4, 2}, 0.15});
  const TopologicalMap t(m);
  int direct = 0;
  for (const auto& e : t.edges()) direct += e.door.empty();
  CHECK(direct == 2);  // Corr-A - Corr-B, Corr-B - Hall
  CHECK(doors_of(m, t, {1, 1}, "Hall").empty());
  CHECK_THROWS_AS(doors_of(m, t, {1, 1}, "Closet"), NoPlan);
}

TEST_CASE("topology: a wall the map draws 0.3 m off the boundary between two rooms still walls it", "[topology]") {
  // Two rooms one above the other, the wall between them on y = 5 but drawn at y = 4.7 (a
  // map error); their only way between is through the corridor beside them. A junction's
  // opening 1.8 m wide, with its walls ending at it, stays open.
  PriorMap m;
  m.places.push_back({"Low", PlaceKind::room, {0, 0, 5, 5}, 0});
  m.places.push_back({"High", PlaceKind::room, {0, 5, 5, 9}, 0});
  m.places.push_back({"Corr", PlaceKind::corridor, {5, 0, 7, 9}, 0});
  m.places.push_back({"Branch", PlaceKind::corridor, {7, 3, 12, 4.8}, 0});
  m.walls.push_back({{0, 4.7}, {5, 4.7}, 0.15});  // drawn 0.3 m off
  m.walls.push_back({{5, 0}, {5, 9}, 0.15});
  m.walls.push_back({{7, 0}, {7, 3}, 0.15});
  m.walls.push_back({{7, 4.8}, {7, 9}, 0.15});
  for (const auto& [id, y, room] : {std::tuple{"DL", 2.0, "Low"}, std::tuple{"DH", 7.0, "High"}}) {
    MapDoor d;
    d.id = id;
    d.at = {5, y};
    d.width_m = 1.0;
    d.wall_angle_rad = std::numbers::pi / 2;
    d.connects = {room, "Corr"};
    m.doors.push_back(d);
  }
  const TopologicalMap t(m);
  int direct = 0;
  for (const auto& e : t.edges()) direct += e.door.empty();
  CHECK(direct == 1);  // Corr - Branch only
  CHECK(doors_of(m, t, {2, 2}, "High") == std::vector<std::string>{"DL", "DH"});
}
