// The topological map: places as nodes, doors and open boundaries as edges, routes that
// avoid doors believed closed.
#include "edi/behaviors/topology.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

namespace {
std::vector<std::string> doors_of(const std::vector<Hop>& hops) {
  std::vector<std::string> out;
  for (const auto& h : hops)
    if (!h.door.empty()) out.push_back(h.door);
  return out;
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

TEST_CASE("topology: the shortest route uses the main door while the map believes it open", "[topology]") {
  const TopologicalMap t(coffee_map());
  const auto r = t.route(t.node("Office"), t.node("Bar"));
  REQUIRE(r);
  CHECK(doors_of(*r) == std::vector<std::string>{"Door-Office", "Door-Main"});
  CHECK(r->front().area == t.node("Office"));
  CHECK(r->back().area == t.node("Cafeteria"));
}

TEST_CASE("topology: a door found closed sends the route through the library", "[topology]") {
  TopologicalMap t(coffee_map());
  t.set_door_state("Door-Main", DoorState::closed);
  const auto r = t.route(t.node("Office"), t.node("Bar"));
  REQUIRE(r);
  CHECK(doors_of(*r) == std::vector<std::string>{"Door-Office", "Door-Library", "Door-Side"});
  t.set_door_state("Door-Side", DoorState::closed);
  CHECK_FALSE(t.route(t.node("Office"), t.node("Bar")));  // no plan: nothing reaches the bar
}

TEST_CASE("topology: areas that overlap or share an unwalled boundary connect directly", "[topology]") {
  PriorMap m;
  m.places.push_back({"Corr-A", PlaceKind::corridor, {0, 0, 8, 2}, 0});
  m.places.push_back({"Corr-B", PlaceKind::corridor, {7, 0, 9, 12}, 0});  // an L: they overlap
  m.places.push_back({"Hall", PlaceKind::room, {9, 4, 15, 10}, 0});     // touches Corr-B only, no wall
  m.places.push_back({"Closet", PlaceKind::room, {0, 2, 4, 5}, 0});      // touches Corr-A behind a wall
  m.walls.push_back({{0, 2}, {4, 2}, 0.15});
  const TopologicalMap t(m);
  const auto r = t.route(t.node("Corr-A"), t.node("Hall"));
  REQUIRE(r);
  CHECK(r->size() == 3);  // Corr-A, Corr-B, Hall
  CHECK(doors_of(*r).empty());
  CHECK_FALSE(t.route(t.node("Corr-A"), t.node("Closet")));
}
