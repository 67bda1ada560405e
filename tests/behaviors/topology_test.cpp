// The topological map: places as nodes, doors and open boundaries as edges; the ways the
// planner finds over it avoid doors believed closed.
#include "edi/behaviors/topology.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/planner.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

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
