// The goal-regression planner, on small topologies, with the shipped behavior schemas.
#include "edi/behaviors/planner.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/rule_set.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using namespace edi::behaviors;

namespace {
MapDoor door(const std::string& id, Vec2 at, std::vector<std::string> connects, bool placed = true) {
  MapDoor d;
  d.id = id;
  d.at = at;
  d.wall_a = d.wall_b = at;
  d.position_known = placed;
  d.connects = std::move(connects);
  return d;
}
// Fig. 9: from Corr-2, along it to the junction with Corr-1, along Corr-1 to Door-5, into
// Room-5. The map knows Door-5 is the doorway between Corr-1 and Room-5, not where it is.
//
//            Room-5          (10..16, 10..14), its door somewhere on Corr-1's wall x = 10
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
  m.doors.push_back(door("Door-5", {10, 7}, {"Corr-1", "Room-5"}, false));
  m.doors.push_back(door("Door-4", {10, 6}, {"Corr-1", "Room-4"}));
  return m;
}
const Planner& planner() {
  static const Planner p = Planner::from_dir(default_rules_dir());
  return p;
}
std::vector<std::string> rules_of(const Plan& p) {
  std::vector<std::string> out;
  for (const auto& s : p.steps) out.push_back(s.context + " -> " + s.behavior);
  for (const auto& s : p.perceptual) out.push_back(s.context + " -> " + s.behavior);
  return out;
}
std::vector<std::string> behaviors_of(const Plan& p) {
  std::vector<std::string> out;
  for (const auto& s : p.steps) out.push_back(s.behavior);
  return out;
}
}  // namespace

TEST_CASE("planner: the plan for Fig. 9's map has exactly the rule structure of Fig. 9", "[planner]") {
  const PriorMap m = fig9();
  const Plan p = planner().plan(m, TopologicalMap(m), {2, 1}, {"in", {"Room-5"}});
  // Fig. 9's rules in its order (each with the goal's negation, which the figure leaves
  // out), then the rule that holds the goal.
  CHECK(rules_of(p) == std::vector<std::string>{
                           "in(Corr-2) AND NOT in(Corr-1) -> FOLLOW(Corr-2)",
                           "in(Corr-1) AND NOT near(Door-5) -> FOLLOW(Corr-1)",
                           "near(Door-5) AND anchored(Door-5) AND NOT in(Room-5) -> CROSS(Door-5)",
                           "in(Room-5) -> STILL",
                           "NOT anchored(Corr-2) AND NOT in(Room-5) -> SENSE(Corr-2)",
                           "NOT anchored(Corr-1) AND NOT in(Room-5) -> SENSE(Corr-1)",
                           "NOT anchored(Door-5) AND NOT in(Room-5) -> FIND(Door-5)",
                       });
  const std::string text = "IF obstacle THEN KEEP-OFF\n" + plan_text(p);
  CHECK_THAT(text,
             Catch::Contains(
                 "IF NOT obstacle AND (near(Door-5) AND anchored(Door-5) AND NOT in(Room-5)) THEN CROSS(Door-5)\n"));
  CHECK_THAT(text, Catch::Contains("IF NOT anchored(Door-5) AND NOT in(Room-5) THEN FIND(Door-5)\n"));
  CHECK(p.doors() == std::vector<std::string>{"Door-5"});
  // The text parses back as context rules.
  const ControlSpace space;
  RuleParseOptions opt;
  opt.external_predicate = [](const std::string&) { return true; };
  CHECK(parse_rules(text, "fig9", space, opt).rules().size() == 8);
}

TEST_CASE("planner: from a corridor into one that abuts it, FOLLOW to the junction, then REACH into it", "[planner]") {
  // Fig. 9's map with Corr-1 drawn edge to edge with Corr-2 (a T's branch starting at the
  // main corridor's wall): following Corr-2 never puts the robot in Corr-1, so FOLLOW claims
  // only to bring it near, and REACH takes it across the junction. Overlapping, the plan is
  // Fig. 9's (above).
  PriorMap m = fig9();
  m.places[1].rect = {8, 2, 10, 14};
  m.doors[0].position_known = true;
  const Plan p = planner().plan(m, TopologicalMap(m), {2, 1}, goal_of("Room-5"));
  CHECK(rules_of(p).front() == "in(Corr-2) AND NOT near(Corr-1) -> FOLLOW(Corr-2)");
  CHECK(behaviors_of(p) == std::vector<std::string>{"FOLLOW(Corr-2)", "REACH(Corr-1)", "FOLLOW(Corr-1)",
                                                    "CROSS(Door-5)", "REACH(Room-5)", "STILL"});
  CHECK(p.steps[1].context == "near(Corr-1) AND in(Corr-2) AND NOT in(Corr-1)");
}

TEST_CASE("planner: across a crossing from either branch, REACH into the main corridor from the branch the robot is in",
          "[planner]") {
  // A crossing: Main (0..20, 4..6), and North (9..11, 6..10) and South (9..11, 0..4), each
  // drawn edge to edge with Main. Room R opens off Main at x = 18. From either branch the
  // way is the branch, REACH(Main) across the junction, Main, the door. REACH's second need
  // (the area it leaves) was bound to whichever branch came first, from the other branch
  // one rule in the chain never held.
  PriorMap m;
  m.places.push_back({"Main", PlaceKind::corridor, {0, 4, 20, 6}, 0});
  m.places.push_back({"North", PlaceKind::corridor, {9, 6, 11, 10}, 0});
  m.places.push_back({"South", PlaceKind::corridor, {9, 0, 11, 4}, 0});
  m.places.push_back({"R", PlaceKind::room, {16, 6, 20, 10}, 0});
  m.walls.push_back({{16, 6}, {20, 6}, 0.15});
  m.doors.push_back(door("D", {18, 6}, {"Main", "R"}));
  for (const auto& [from, at] : {std::pair<std::string, Vec2>{"South", {10, 1}}, {"North", {10, 9}}}) {
    INFO("from " << from);
    const Plan p = planner().plan(m, TopologicalMap(m), at, goal_of("R"));
    REQUIRE(p.steps.size() >= 3);
    CHECK(p.steps[0].behavior == "FOLLOW(" + from + ")");
    CHECK(p.steps[1].behavior == "REACH(Main)");
    CHECK(p.steps[1].context == "near(Main) AND in(" + from + ") AND NOT in(Main)");
  }
}

TEST_CASE("planner: a door the map places needs no FIND, and a goto ends reaching the place", "[planner]") {
  PriorMap m = fig9();
  m.doors[0].position_known = true;
  const Plan p = planner().plan(m, TopologicalMap(m), {2, 1}, goal_of("Room-5"));
  CHECK(behaviors_of(p) ==
        std::vector<std::string>{"FOLLOW(Corr-2)", "FOLLOW(Corr-1)", "CROSS(Door-5)", "REACH(Room-5)", "STILL"});
  CHECK(p.steps[2].context == "near(Door-5) AND NOT in(Room-5)");
  CHECK(p.steps[3].context == "in(Room-5) AND NOT reached(Room-5)");
  CHECK(p.perceptual.size() == 2);
}

TEST_CASE("planner: a blocked route yields a different plan, and no route no plan", "[planner]") {
  PriorMap m = fig9();
  m.doors[0].position_known = true;
  // A second way into Room-5, from Room-4.
  m.doors.push_back(door("Door-45", {13, 9}, {"Room-4", "Room-5"}));
  TopologicalMap t(m);
  CHECK(planner().plan(m, t, {2, 1}, goal_of("Room-5")).doors() == std::vector<std::string>{"Door-5"});
  t.set_door_state("Door-5", DoorState::closed);
  const Plan p = planner().plan(m, t, {2, 1}, goal_of("Room-5"));
  CHECK(behaviors_of(p) == std::vector<std::string>{"FOLLOW(Corr-2)", "FOLLOW(Corr-1)", "CROSS(Door-4)",
                                                    "REACH(Door-45)", "CROSS(Door-45)", "REACH(Room-5)", "STILL"});
  CHECK(p.doors() == std::vector<std::string>{"Door-4", "Door-45"});
  t.set_door_state("Door-45", DoorState::closed);
  CHECK_THROWS_AS(planner().plan(m, t, {2, 1}, goal_of("Room-5")), NoPlan);
  CHECK_THROWS_WITH(planner().plan(m, t, {2, 1}, goal_of("Room-9")), Catch::Contains("no place 'Room-9'"));
}

TEST_CASE("planner: across a long corridor, the route is the shortest from door to door, not by the corridor's middle",
          "[planner]") {
  // A corridor C 24 m long (y 4.6..6.5). North of it R1 (x 0..4.8) and R2 (x 4.8..10),
  // each with a door onto C (D1 at x 1.5, D2 at x 7.5) and a door between them (D12);
  // south of it R5 (x 0..3.8), its door D5 at x 2. From R1 to R5 the way is D1, across C,
  // D5: 5 m. Costed by C's centre (x 12), D2 is 4.5 m nearer it than D1, and the route ran
  // through R2: three doors and 13 m.
  PriorMap m;
  m.places.push_back({"C", PlaceKind::corridor, {0, 4.6, 24, 6.5}, 0});
  m.places.push_back({"R1", PlaceKind::room, {0, 6.5, 4.8, 12}, 0});
  m.places.push_back({"R2", PlaceKind::room, {4.8, 6.5, 10, 12}, 0});
  m.places.push_back({"R5", PlaceKind::room, {0, 0, 3.8, 4.6}, 0});
  m.doors.push_back(door("D1", {1.5, 6.5}, {"R1", "C"}));
  m.doors.push_back(door("D2", {7.5, 6.5}, {"R2", "C"}));
  m.doors.push_back(door("D12", {4.8, 8.5}, {"R1", "R2"}));
  m.doors.push_back(door("D5", {2.0, 4.6}, {"C", "R5"}));
  TopologicalMap t(m);
  CHECK(planner().plan(m, t, {2.4, 8.85}, goal_of("R5")).doors() == std::vector<std::string>{"D1", "D5"});
  // From the middle of R2, its own door onto C is the way, not D12 and D1: 0.8 m shorter,
  // and a door more.
  CHECK(planner().plan(m, t, {7.0, 9.5}, goal_of("R5")).doors() == std::vector<std::string>{"D2", "D5"});
  // D1 shut, the way round is through R2.
  t.set_door_state("D1", DoorState::closed);
  CHECK(planner().plan(m, t, {2.4, 8.85}, goal_of("R5")).doors() == std::vector<std::string>{"D12", "D2", "D5"});
}

TEST_CASE("planner: fetch is there, wait, and back", "[planner]") {
  PriorMap m = fig9();
  m.doors[0].position_known = true;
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
  // Once delivering, only the way back is planned.
  const TopologicalMap t(m);
  CHECK(planner().plan_task(m, t, {14.5, 11.5}, task, true).legs.size() == 1);
}

TEST_CASE("schemas: parsed from text, bad ones named by file, line and column", "[planner]") {
  const Schema s = parse_schema(
      "# c\nbehavior CROSS(?d)\nstatic door(?d), open(?d)\nrequires near(?d)\n"
      "requires anchored(?d) if unplaced(?d)\nachieves in(?a) if side(?d, ?a)\n",
      "cross.schema");
  CHECK(s.behavior == "CROSS");
  CHECK(s.params == std::vector<std::string>{"?d"});
  CHECK(s.statics.size() == 2);
  REQUIRE(s.requires_.size() == 2);
  CHECK(s.requires_[1].when.front().str() == "unplaced(?d)");
  CHECK(s.achieves.front().atom.str() == "in(?a)");
  CHECK_THROWS_WITH(parse_schema("behavior X\nrequires close(?d)\n", "x.schema"),
                    Catch::StartsWith("x.schema:2:10: found 'close'; expected a fuzzy proposition"));
  CHECK_THROWS_WITH(parse_schema("requires in(?a)\n", "y.schema"),
                    Catch::StartsWith("y.schema:1:1: found 'requires'; expected 'behavior"));
  CHECK_THROWS_WITH(parse_schema("behavior X\nachieves in(?a, ?b)\n", "z.schema"),
                    Catch::Contains("z.schema:2:10: found in with 2 argument(s); expected 1"));
  CHECK_THROWS_WITH(parse_schema("behavior X\nstatic side(?d ?a)\n", "w.schema"),
                    Catch::Contains("w.schema:2:16: found '?a'; expected ')'"));
  // A variable bound nowhere but in a conditional line.
  CHECK_THROWS_WITH(Planner({parse_schema("behavior STILL\nachieves stopped\n", "s"),
                             parse_schema("behavior X(?a)\nrequires near(?b) if door(?b)\n", "x")}),
                    Catch::Contains("found ?b only in a conditional 'requires' line"));
  CHECK_THROWS_WITH(Planner({}), Catch::Contains("found no behavior that achieves 'stopped'"));
}
