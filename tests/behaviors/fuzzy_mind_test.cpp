// The fuzzy mind end to end, and the paper-figure levels.
#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>

using namespace edi;
using namespace edi::behaviors;

namespace {
engine::EpisodeResult run(const std::string& level, std::uint64_t seed, engine::EpisodeOptions opt = {}) {
  opt.seed = seed;
  return engine::run_episode(engine::load_level(test::source_path("levels/" + level)).level, opt);
}
MapDoor door(const std::string& id, Vec2 at, double wall_angle_rad, DoorState state,
             std::vector<std::string> connects) {
  MapDoor d;
  d.id = id;
  d.at = at;
  d.wall_angle_rad = wall_angle_rad;
  d.state = state;
  d.connects = std::move(connects);
  return d;
}
// A start known to a centimetre, but not `exact` (which would re-centre a spot it is on).
void start_at(MindSetup& s, const Pose2& pose) {
  s.belief.kind = Belief::Kind::uncertain;
  s.belief.sigma_x_m = s.belief.sigma_y_m = 0.01;
  s.belief.pose = pose;
}
const engine::Check& check(const engine::EpisodeResult& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return c;
  FAIL("no check " << name);
  throw;
}
// Steps the mind one control cycle with nothing sensed, the robot carried `forward_m`
// straight ahead (odometry only): where the robot is, without the world.
struct Carry {
  FuzzyMind& m;
  double t = 0;
  void operator()(double forward_m) {
    Perception p;
    p.time_s = (t += 0.1);
    p.odometry.dx_m = forward_m;
    m.step(p);
  }
};
}  // namespace

TEST_CASE("mind: without a plan in the level, the planner makes one", "[mind]") {
  MindSetup s;
  s.task.kind = TaskSpec::Kind::wander;
  CHECK(FuzzyMind(s).plan_text() == "IF 1 THEN KEEP-OFF\n");
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  s.belief.pose = {1, 1, 0};
  const FuzzyMind m(s);
  CHECK_THAT(m.plan_text(), Catch::StartsWith("IF obstacle THEN KEEP-OFF\n"));
  CHECK_THAT(m.plan_text(), Catch::Contains("THEN REACH(A)"));
  CHECK_THAT(m.plan_text(), Catch::Contains("(reached(A)) THEN STILL"));
}

TEST_CASE("mind: a spot the robot starts on, its pose known, is where it stands, not so from a belief", "[mind]") {
  MindSetup s;
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 8, 8}, 0});
  s.map.places.push_back({"Desk", PlaceKind::spot, {1, 1, 2, 2}, 0});
  s.map.places.push_back({"Bar", PlaceKind::spot, {5, 5, 6, 6}, 0});
  s.task.kind = TaskSpec::Kind::fetch;
  s.task.pickup = "Bar";
  s.task.deliver = "Desk";
  s.localization.map_uncertainty_m = 0.3;
  s.belief.pose = {2.2, 1.3, 0};  // off the map's Desk, by less than the map may be off
  const Vec2 desk = FuzzyMind(s).descriptors()->place("Desk")->rect.center();
  CHECK(desk.x() == Approx(2.2));
  CHECK(desk.y() == Approx(1.3));
  CHECK(FuzzyMind(s).descriptors()->place("Bar")->rect.center().x() == Approx(5.5));
  s.belief.pose = {2.5, 1.3, 0};  // further off than that: not on it
  CHECK(FuzzyMind(s).descriptors()->place("Desk")->rect.center().x() == Approx(1.5));
  s.belief.pose = {1.2, 1.3, 0};
  s.belief.kind = Belief::Kind::uncertain;
  s.belief.sigma_x_m = s.belief.sigma_y_m = 0.5;
  CHECK(FuzzyMind(s).descriptors()->place("Desk")->rect.center().x() == Approx(1.5));
}

namespace {
// A fetch in one 8 x 8 m room: the Bar a metre square at (4..5, 4..5), the Desk at `desk`.
MindSetup coffee_room(const Rect& desk, double handoff_s) {
  MindSetup s;
  s.map.size = {8, 8};
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 8, 8}, 0});
  s.map.places.push_back({"Bar", PlaceKind::spot, {4, 4, 5, 5}, 0});
  s.map.places.push_back({"Desk", PlaceKind::spot, desk, 0});
  s.task.kind = TaskSpec::Kind::fetch;
  s.task.pickup = "Bar";
  s.task.deliver = "Desk";
  s.task.handoff_s = handoff_s;
  return s;
}
}  // namespace

TEST_CASE("mind: at the pickup, the load cell says whether the pour came, and not served the robot stands elsewhere",
          "[mind]") {
  MindSetup s = coffee_room({1, 1, 2, 2}, 5);
  start_at(s, {4.4, 4.5, 0});  // on the Bar, short of its centre coming from the west
  auto wait = [&](FuzzyMind& m, std::optional<bool> full, double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 10); ++k) {
      Perception p;
      p.time_s = 0.1 * (k + 1);
      p.cup_full = full;
      m.step(p);
    }
  };
  auto tried_elsewhere = [](const FuzzyMind& m) {
    return std::any_of(m.view().events.begin(), m.view().events.end(),
                       [](const MindEvent& e) { return describe(e).rfind("not served at Bar", 0) == 0; });
  };
  {
    FuzzyMind m(s);
    wait(m, false, 7.0);  // the pour's 5 s and a second's margin, and the cup still light
    CHECK(tried_elsewhere(m));
    const Vec2 next = m.descriptors()->place("Bar")->rect.center();
    CHECK((next - Vec2(4.5, 4.5)).norm() == Approx(0.35));
    CHECK(next.x() > 4.8);  // first further on, the way it came
  }
  for (const std::optional<bool> full : {std::optional<bool>(true), std::optional<bool>()}) {
    FuzzyMind m(s);  // served (or no load cell: the clock is trusted)
    wait(m, full, 7.0);
    CHECK_FALSE(tried_elsewhere(m));
    CHECK(m.descriptors()->place("Bar")->rect.center().x() == Approx(4.5));
  }
}

TEST_CASE(
    "mind: at the delivery, the load cell says whether the coffee was taken, and not taken the robot stands "
    "elsewhere",
    "[mind]") {
  // The Desk lies over the Bar, so that the robot, standing still, is served and then at
  // the delivery. Taken, the cup goes light; still heavy two seconds on, the robot is not
  // where it believes, and tries a spot a third of a metre further on.
  MindSetup s = coffee_room({4, 4, 5, 5}, 1);
  start_at(s, {4.4, 4.5, 0});  // on both, short of their centre coming from the west
  // The load cell: heavy from the pour (at 1 s) until `taken_at_s`; none at all if unset.
  auto run_for = [&](FuzzyMind& m, bool cell, double taken_at_s, double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 10); ++k) {
      Perception p;
      p.time_s = 0.1 * (k + 1);
      if (cell) p.cup_full = p.time_s >= 1.0 && p.time_s < taken_at_s;
      m.step(p);
    }
  };
  auto tried_elsewhere = [](const FuzzyMind& m) {
    return std::any_of(m.view().events.begin(), m.view().events.end(),
                       [](const MindEvent& e) { return describe(e).rfind("not taken at Desk", 0) == 0; });
  };
  {
    FuzzyMind m(s);
    run_for(m, true, INFINITY, 5.0);  // served, and never taken
    CHECK(tried_elsewhere(m));
    const Vec2 next = m.descriptors()->place("Desk")->rect.center();
    CHECK((next - Vec2(4.5, 4.5)).norm() == Approx(0.35));
    CHECK(next.x() > 4.8);  // first further on, the way it came
  }
  for (const bool cell : {true, false}) {
    FuzzyMind m(s);  // taken at 2 s (or no load cell: nothing says otherwise)
    run_for(m, cell, 2.0, 5.0);
    CHECK_FALSE(tried_elsewhere(m));
    CHECK(m.descriptors()->place("Desk")->rect.center().x() == Approx(4.5));
  }
}

TEST_CASE("mind: with no way to the goal, the robot waits and then plans again", "[mind]") {
  MindSetup s;
  s.map.size = {10, 5};
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.map.places.push_back({"B", PlaceKind::room, {5, 0, 10, 5}, 0});
  s.map.doors.push_back(door("D", {5, 2.5}, std::numbers::pi / 2, DoorState::closed, {"A", "B"}));
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "B";
  s.belief.pose = {2, 2, 0};
  FuzzyMind m(s);
  auto no_plans = [&] {
    return std::count_if(m.view().events.begin(), m.view().events.end(),
                         [](const MindEvent& e) { return describe(e).rfind("no plan", 0) == 0; });
  };
  CHECK(no_plans() == 1);
  for (int k = 1; k <= 250; ++k) {
    Perception p;
    p.time_s = 0.1 * k;
    m.step(p);
  }
  CHECK(no_plans() == 2);  // tried again after 20 s (the door is still believed shut)
}

TEST_CASE("mind: a leg planned from a doorway starts: its first step is in context before the robot is through",
          "[mind]") {
  // A replan may find the robot in a doorway (wedged at a jamb): the plan starts in the
  // room beyond, but in() holds on neither side of a doorway. The first step must drive.
  MindSetup s;
  s.map.size = {10, 5};
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.map.places.push_back({"B", PlaceKind::room, {5, 0, 10, 5}, 0});
  s.map.places.push_back({"S", PlaceKind::spot, {8, 2, 9, 3}, 0});
  s.map.doors.push_back(door("D", {5, 2.5}, std::numbers::pi / 2, DoorState::open, {"A", "B"}));
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "S";
  start_at(s, {5.05, 2.5, 0});  // on the door's line, just inside B
  FuzzyMind m(s);
  REQUIRE_THAT(m.plan_text(), Catch::Contains("(in(B) AND NOT reached(S)) THEN REACH(S)"));
  Perception p;
  p.time_s = 0.1;
  m.step(p);
  double reach = -1;
  for (const auto& a : m.view().activations)
    if (a.name == "REACH(S)") reach = a.degree;
  CHECK(reach > 0.9);
}

TEST_CASE("mind: a replan starts from the area the robot was last surely in, not one the estimate has drifted into",
          "[mind]") {
  // The map's corridor C and room R overlap by 0.2 m (each a little off). The door D
  // between them at x = 6 is believed shut; E, at x = 9.5, is open. The robot is in C and
  // its estimate drifts up into the overlap (pressed against D): a replan from there must
  // still go by E, not take the robot for in R already.
  MindSetup s;
  s.map.size = {12, 8};
  s.map.places.push_back({"C", PlaceKind::corridor, {0, 0, 12, 2.5}, 0});
  s.map.places.push_back({"R", PlaceKind::room, {4, 2.3, 12, 8}, 0});
  s.map.places.push_back({"S", PlaceKind::spot, {6, 5, 7, 6}, 0});
  s.map.doors.push_back(door("D", {6, 2.4}, 0, DoorState::closed, {"C", "R"}));
  s.map.doors.push_back(door("E", {9.5, 2.4}, 0, DoorState::open, {"C", "R"}));
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "S";
  start_at(s, {6, 1.2, std::numbers::pi / 2});
  FuzzyMind m(s);
  REQUIRE(m.task_plan().legs.front().doors() == std::vector<std::string>{"E"});
  Carry step{m};
  for (int k = 0; k < 10; ++k) step(0.0);
  for (int k = 0; k < 100; ++k) step(0.0115);  // to y = 2.35: in both as the map has them
  for (int k = 0; k < 650; ++k) step(0.0);     // no progress for 60 s: replan
  std::string last;
  for (const auto& e : m.view().events)
    if (e.kind == MindEvent::Kind::replan) last = describe(e);
  CHECK(last == "replan via E");
}

TEST_CASE("mind: a robot that strays through an open door out of its plan's areas plans again from where it is",
          "[mind]") {
  // A corridor C along y = 0..2 with rooms A (x 0..6) and B (x 6..12) above it, each with
  // an open door onto it, DA at x = 3 and DB at x = 9. The goal S is in B. The robot starts
  // in C by DA facing A, is carried 2 m forward, through DA into A, and stands there: the
  // plan (FOLLOW(C), CROSS(DB), ...) has no step for A. It plans again, from A (not from C,
  // the area it was last surely in): by DA and DB. The carrying stands for a swerve round
  // someone that ends through a doorway.
  MindSetup s;
  s.map.size = {12, 6};
  s.map.places.push_back({"C", PlaceKind::corridor, {0, 0, 12, 2}, 0});
  s.map.places.push_back({"A", PlaceKind::room, {0, 2, 6, 6}, 0});
  s.map.places.push_back({"B", PlaceKind::room, {6, 2, 12, 6}, 0});
  s.map.places.push_back({"S", PlaceKind::spot, {9, 4, 10, 5}, 0});
  s.map.walls.push_back({{0, 2}, {12, 2}, 0.15});
  s.map.walls.push_back({{6, 2}, {6, 6}, 0.15});
  s.map.doors.push_back(door("DA", {3, 2}, 0, DoorState::open, {"C", "A"}));
  s.map.doors.push_back(door("DB", {9, 2}, 0, DoorState::open, {"C", "B"}));
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "S";
  start_at(s, {3, 1.0, std::numbers::pi / 2});
  FuzzyMind m(s);
  REQUIRE(m.task_plan().legs.front().doors() == std::vector<std::string>{"DB"});
  Carry step{m};
  for (int k = 0; k < 10; ++k) step(0.0);
  for (int k = 0; k < 100; ++k) step(0.0145);  // to y = 2.45: through DA, not yet surely in A
  std::vector<std::string> replans;
  for (int k = 0; k < 60; ++k) step(0.0);  // 6 s, well short of the 60 s of no progress
  for (const auto& e : m.view().events)
    if (e.kind == MindEvent::Kind::replan) replans.push_back(describe(e));
  REQUIRE_FALSE(replans.empty());
  CHECK(replans.front() == "replan via DA, DB");
}

TEST_CASE("mind: across the edge where two corridors abut, some step of the plan is in charge all the way", "[mind]") {
  // A corridor A along y = 0..2 and a branch B above it, x = 4..6, drawn edge to edge at
  // y = 2 (a T). The goal S is up the branch. The robot, in A below the branch and facing
  // it, is carried 2.5 m north across the edge: REACH(B) needs in(A), the steps in B need
  // in(B), and measured from the walls alone neither held for the 0.2 m either side of the
  // edge. Now some step of the plan (or KEEP-OFF) is in context at every cycle.
  MindSetup s;
  s.map.size = {10, 10};
  s.map.places.push_back({"A", PlaceKind::corridor, {0, 0, 10, 2}, 0});
  s.map.places.push_back({"B", PlaceKind::corridor, {4, 2, 6, 10}, 0});
  s.map.places.push_back({"S", PlaceKind::spot, {4.5, 7.5, 5.5, 8.5}, 0});
  s.map.walls.push_back({{0, 2}, {4, 2}, 0.15});
  s.map.walls.push_back({{6, 2}, {10, 2}, 0.15});
  s.map.walls.push_back({{4, 2}, {4, 10}, 0.15});
  s.map.walls.push_back({{6, 2}, {6, 10}, 0.15});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "S";
  start_at(s, {5, 1.0, std::numbers::pi / 2});
  FuzzyMind m(s);
  REQUIRE_THAT(m.plan_text(), Catch::Contains("THEN REACH(B)"));
  Carry step{m};
  double weakest = 1.0;
  for (int k = 0; k < 125; ++k) {
    step(k < 10 ? 0.0 : 0.02);  // to y = 3.3
    if (k < 10) continue;
    double top = 0.0;
    for (const auto& a : m.view().activations)
      if (a.name.rfind("SENSE", 0) != 0) top = std::max(top, a.degree);
    weakest = std::min(weakest, top);
  }
  CHECK(weakest > 0.3);
}

TEST_CASE("mind: a plan naming an unknown behavior or place is a rule error with its line", "[mind]") {
  MindSetup s;
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  s.task.plan_file = "p.plan";
  s.task.plan_text = "IF obstacle THEN KEEP-OFF\nIF NOT obstacle THEN DANCE(A)\n";
  try {
    FuzzyMind m(s);
    FAIL("built");
  } catch (const RuleError& e) {
    CHECK(e.line() == 2);
    CHECK_THAT(e.what(), Catch::Contains("found behavior 'DANCE(A)'"));
  }
  s.task.plan_text = "IF NOT obstacle THEN REACH(Nowhere)\n";
  CHECK_THROWS_AS(FuzzyMind(s), RuleError);
  s.task.plan_text = "IF nearby(A) THEN REACH(A)\n";
  CHECK_THROWS_WITH(FuzzyMind(s), Catch::Contains("unknown predicate 'nearby(A)'"));
}

TEST_CASE("levels: corridor_follow (Fig. 5) passes, keeping to the real centerline only thanks to anchoring",
          "[levels][mind]") {
  double anchored_error = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto r = run("corridor_follow.json", seed);
    INFO("seed " << seed);
    CHECK(r.passed);
    if (seed == 1) anchored_error = *check(r, "max_centerline_error_m").value;
  }
  // The same run with the descriptor left where the 0.5 m-off map put it, and the pose by
  // dead reckoning alone (self-localization against the same wrong map would put the robot
  // in the map's frame, which makes up for the corridor's offset as anchoring does), and
  // REACH's way planned on the map alone (round the walls the sonars find, it too keeps
  // off the real ones).
  engine::EpisodeOptions blind;
  blind.mind_factory = [](const MindSetup& s) {
    FuzzyMindDef def;
    def.anchoring.enabled = false;
    def.plan_round_sensed = false;
    MindSetup dead_reckoning = s;
    dead_reckoning.localization.kind = LocalizationSpec::Kind::none;
    return std::make_unique<FuzzyMind>(dead_reckoning, def);
  };
  // Blind, it keeps to the map's centerline, 0.5 m and 5 deg off the real one, as far off it
  // as KEEP-OFF lets it go: on average several times farther from the real one. (The
  // level's own check, 0.2 m on average, is loose: blind, the robot runs at 0.18 m and,
  // pressed to the wall below the map's End, stops inside the real one.)
  const auto r = run("corridor_follow.json", 1, blind);
  CHECK(*check(r, "max_centerline_error_m").value > 3 * anchored_error);
  CHECK(*check(r, "max_centerline_error_m").value > 0.15);
}

TEST_CASE("levels: wander (Fig. 6): KEEP-OFF alone, 300 s, no collisions, 40 m, smooth", "[levels][mind]") {
  const auto r = run("wander.json", 1);
  CHECK(r.passed);
  CHECK(check(r, "min_distance_m").passed);
  CHECK(check(r, "max_rms_jerk_mps3").passed);
}

TEST_CASE("levels: door_offset (Fig. 8): through a door 0.4 m off its map position", "[levels][mind]") {
  for (std::uint64_t seed : {1, 2}) {
    const auto r = run("door_offset.json", seed);
    INFO("seed " << seed);
    CHECK(r.passed);
    CHECK(check(r, "max_collisions").passed);
  }
}

TEST_CASE("mind: the fuzzy mind shows its descriptors, grid, rules and H through MindInspection", "[mind]") {
  MindSetup s;
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::go_to;
  s.task.place = "A";
  s.belief.pose = {1, 1, 0};
  const FuzzyMind fuzzy(s);
  const Mind& m = fuzzy;  // what the engine and render hold
  // The corridors and doors of the map, as anchored (none here: one room), the walls seen
  // (none yet) and the grid, as plain data.
  CHECK(m.seen_corridors().empty());
  CHECK(m.seen_doors().empty());
  CHECK(m.seen_walls().empty());
  REQUIRE(m.occupancy_grid().has_value());
  CHECK(m.occupancy_grid()->cells == fuzzy.occupancy()->def().cells);
  CHECK(m.occupancy_grid()->values == fuzzy.occupancy()->cells().data());
  CHECK(m.rule_for("KEEP-OFF") == "IF obstacle THEN KEEP-OFF");
  CHECK_THAT(m.rule_for("REACH(A)"), Catch::StartsWith("IF ") && Catch::EndsWith(" THEN REACH(A)"));
  CHECK(m.rule_for("CROSS(nowhere)").empty());
  // H, on a level's floor: the start is possible, a pose 3 m off is not.
  const engine::Level L = engine::load_level(test::source_path("levels/empty_room.json")).level;
  MindSetup room = engine::build_mind_setup(L, 1);
  const Pose2 start = room.belief.pose;
  const FuzzyMind located(room);
  REQUIRE(located.location_possibility(start).has_value());
  CHECK(*located.location_possibility(start) > 0.5);
  CHECK(*located.location_possibility({start.x_m + 3, start.y_m, start.theta_rad}) < 0.5);
  room.localization.kind = LocalizationSpec::Kind::none;
  CHECK_FALSE(FuzzyMind(room).location_possibility(start).has_value());
}

namespace {
// The recipe of docs/mind.md, "Adding a behavior", followed from outside the library: a
// rule file and a schema in a rules directory, one class, one registry line.
class Spin final : public FuzzyBehavior {
public:
  Spin(const std::string& dir, const ControlSpace& space)
      : FuzzyBehavior("SPIN", load_rules(dir + "/spin.rules", space)) {}
  void update(const BehaviorInputs&) override { rules_mut().update_predicates(); }
  static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Spin>(a.rules_dir, a.space);
  }
};
}  // namespace

TEST_CASE("mind: a behavior added by the recipe (rule file, schema, class, registry line) runs in a plan",
          "[mind][registry]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "edi_recipe_rules";
  fs::remove_all(dir);
  fs::copy(test::source_path("behaviors/rules"), dir);
  std::ofstream(dir / "spin.rules") << "# SPIN: turn left on the spot.\ninclude \"terms.rules\"\n"
                                       "IF 1 THEN turn sharp_left\nIF 1 THEN speed stop\n";
  std::ofstream(dir / "spin.schema")
      << "# SPIN, for the planner: stops, from anywhere.\nbehavior SPIN\nachieves stopped\n";
  add_behavior_type({"SPIN", BehaviorArg::none, &Spin::build});
  CHECK_THAT(behavior_names_expected(), Catch::EndsWith(", or SPIN"));
  CHECK_NOTHROW(Planner::from_dir(dir.string()));  // its schema is read with the others

  MindSetup s;
  s.map.places.push_back({"A", PlaceKind::room, {0, 0, 5, 5}, 0});
  s.task.kind = TaskSpec::Kind::wander;
  s.task.plan_file = "spin.plan";
  s.task.plan_text = "IF 1 THEN SPIN\n";
  s.belief.pose = {2, 2, 0};
  FuzzyMindDef def;
  def.rules_dir = dir.string();
  FuzzyMind m(s, def);
  Command c;
  for (int i = 0; i < 20; ++i) c = m.step(Perception{0.1 * i, {}, {}, {}});
  CHECK(c.turn_rps > 0.5);  // sharp left, through the velocity layer's ramp
  CHECK(std::abs(c.speed_mps) < 0.05);
  REQUIRE(m.view().activations.size() == 1);
  CHECK(m.view().activations[0].name == "SPIN");
  CHECK(m.view().activations[0].degree == 1.0);
  remove_behavior_type("SPIN");
  CHECK(find_behavior_type("SPIN") == nullptr);
  fs::remove_all(dir);
}
