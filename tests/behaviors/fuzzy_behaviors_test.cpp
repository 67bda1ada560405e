// Each behavior alone: its inputs from the state, its recommendation by its rules.
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "behavior_test_support.hpp"
#include "behaviors/face.hpp"
#include "behaviors/follow.hpp"
#include "behaviors/keep_off.hpp"
#include "behaviors/reach.hpp"
#include "behaviors/sense.hpp"
#include "edi/behaviors/defuzzify.hpp"
#include "edi/behaviors/path_grid.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace edi;
using namespace edi::behaviors;
using namespace edi::behaviors::test_support;

TEST_CASE("KEEP-OFF: an obstacle ahead-right turns the robot left and slows it", "[behaviors]") {
  KeepOff k(kDir, kSpace);
  PriorMap map;
  Descriptors desc(map);
  const SensingMemory clear = memory_with({});
  const Out free = recommend(k, {{0, 0, 0}, &clear, &desc, 0.25});
  CHECK(free.speed_mps > 0.25);
  CHECK(free.turn_dps == 0.0);  // no turn rule fires: straight on
  const SensingMemory right = memory_with({{0.9, -0.2}});
  const Out away = recommend(k, {{0, 0, 0}, &right, &desc, 0.25});
  CHECK(away.turn_dps > 30);
  CHECK(away.speed_mps < free.speed_mps - 0.05);
  const SensingMemory wall = memory_with({{0.4, 0.05}, {0.4, -0.05}});
  CHECK(recommend(k, {{0, 0, 0}, &wall, &desc, 0.25}).speed_mps < 0.05);  // all but stopped
}

TEST_CASE("REACH: turns toward the target, drives, and stops on it", "[behaviors]") {
  PriorMap map;
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  Reach r(kDir, kSpace, "P", {3, 0});
  const Out ahead = recommend(r, {{0, 0, 0}, &none, &desc, 0.25});
  CHECK(std::abs(ahead.turn_dps) < 1);
  CHECK(ahead.speed_mps > 0.25);
  const Out left = recommend(r, {{0, 0, -1.2}, &none, &desc, 0.25});  // target 69 deg to the left
  CHECK(left.turn_dps > 40);
  CHECK(left.speed_mps < 0.05);  // turn first
  const Out there = recommend(r, {{2.95, 0, 0}, &none, &desc, 0.25});
  CHECK(there.speed_mps < 0.02);
  CHECK(r.here() > 0.9);
}

TEST_CASE("REACH: close to its target and a little off it, turns to face it, and does not circle it", "[behaviors]") {
  // The target 0.3 m away, 30 deg to the left: driving on would pass it 0.15 m off, at the
  // edge of where it is reached, and the robot would drive past, turn round behind it
  // and pass it again, for ever (a goto ran out of time inside its spot, so). It stops and
  // turns to face it first. Straight ahead at the same distance, it drives on to it.
  PriorMap map;
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  const double b = deg_to_rad(30);
  Reach r(kDir, kSpace, "P", {0.3 * std::cos(b), 0.3 * std::sin(b)});
  const Out off = recommend(r, {{0, 0, 0}, &none, &desc, 0.25});
  CHECK(off.speed_mps < 0.01);  // (0.06 m/s before it was pinned: a "slow" in the blend)
  CHECK(off.turn_dps > 10);
  const Out facing = recommend(r, {{0, 0, b}, &none, &desc, 0.25});
  CHECK(facing.speed_mps > 0.05);
}

TEST_CASE("REACH: a spot the sonars find against something is reached from beside it", "[behaviors]") {
  // The spot P is centred at (5, 5); the grid holds a desk's face 0.2 m beyond its centre
  // (the estimate 0.47 m off, the real desk lies across the spot as believed). The robot
  // stands where the way round what was found ends, 0.2 m short of P's centre: that is
  // there. Measured to P's centre, it was not, and the robot circled the spot with KEEP-OFF
  // turning it off the desk until the time ran out (coffee_run).
  PriorMap map;
  map.size = {10, 10};
  map.places.push_back({"P", PlaceKind::spot, {4.5, 4.5, 5.5, 5.5}, 0});
  Descriptors desc(map);
  const PathGrid paths(map, 0.25);
  const SensingMemory none = memory_with({});
  const Pose2 below{5, 3, deg_to_rad(90)};
  OccupancyGrid grid;
  std::vector<SonarReading> face;
  for (double x = -1.0; x <= 1.0; x += 0.05) {
    SonarReading r;
    r.angle_rad = std::atan2(-x, 2.2);
    r.range_m = std::hypot(2.2, x);
    r.max_range_m = 5;
    face.push_back(r);
  }
  for (int k = 0; k < 4; ++k) grid.update(below, face);
  Reach r(kDir, kSpace, "P", {5, 5});
  recommend(r, {below, &none, &desc, 0.25, &paths, &grid});  // out of context: no way planned
  r.set_context(1.0);
  recommend(r, {below, &none, &desc, 0.25, &paths, &grid});
  const Pose2 beside{5, 4.8, deg_to_rad(90)};
  recommend(r, {beside, &none, &desc, 0.25, &paths, &grid});
  CHECK(r.here() > 0.5);
  Reach blind(kDir, kSpace, "P", {5, 5});  // without the grid: P's centre, 0.2 m on
  blind.set_context(1.0);
  recommend(blind, {beside, &none, &desc, 0.25, &paths});
  CHECK(blind.here() < 0.9);
  CHECK(r.here() > blind.here() + 0.3);
}

TEST_CASE("FACE: turns on the spot toward the target", "[behaviors]") {
  PriorMap map;
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  Face f(kDir, kSpace, "P", {0, -2});
  const Out o = recommend(f, {{0, 0, 0}, &none, &desc, 0.25});
  CHECK(o.turn_dps < -15);
  CHECK(std::abs(o.speed_mps) < 0.02);
}

namespace {
// A map with one corridor "C" along x, 20 m long and `width` wide.
PriorMap corridor_c(double width) {
  PriorMap map;
  map.places.push_back({"C", PlaceKind::corridor, {0, 0, 20, width}, 0});
  return map;
}
// Echoes of what stands 1.5 m ahead, at these offsets to the left (a body's front), and
// the grid after seeing them four times from `from`: it holds them.
std::vector<SonarReading> front_of(std::initializer_list<double> ys) {
  std::vector<SonarReading> out;
  for (double y : ys) {
    SonarReading r;
    r.angle_rad = std::atan2(y, 1.5);
    r.range_m = std::hypot(1.5, y);
    r.max_range_m = 5;
    out.push_back(r);
  }
  return out;
}
// FOLLOW in corridor "C", 2.4 m wide, heading for its far end, with no echoes in memory.
struct CorridorC {
  PriorMap map = corridor_c(2.4);
  Descriptors desc{map};
  SensingMemory none = memory_with({});
  Follow follow{kDir, kSpace, "C", {20, 1.2}};
  [[nodiscard]] BehaviorInputs inputs(const Pose2& pose, const OccupancyGrid* grid) {
    return {pose, &none, &desc, 0.25, nullptr, grid};
  }
};
OccupancyGrid grid_seeing(const Pose2& from, const std::vector<SonarReading>& echoes) {
  OccupancyGrid grid;
  for (int k = 0; k < 4; ++k) grid.update(from, echoes);
  return grid;
}
}  // namespace

TEST_CASE("SENSE: slows along its corridor, crawls turning into it, and only slows crossing it", "[behaviors]") {
  // In corridor C (along x): along its axis, slow, so that the side sonars gather both
  // walls; turning into it (30 deg off), slower still. Across it (a door's crossing, 90
  // deg off) the side sonars look along the corridor and fit nothing at any speed: no
  // slower than along it. At half the doorway's speed, crossings from a corridor into
  // rooms took a tenth of every route's time.
  const PriorMap map = corridor_c(2.4);
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  auto at = [&](double heading_deg) {
    Sense s(kDir, kSpace, "C");
    return recommend(s, {{5, 1.2, deg_to_rad(heading_deg)}, &none, &desc, 0.25}).speed_mps;
  };
  const double along = at(0), turning = at(30), across = at(90), across_back = at(-90);
  CHECK(along > 0.12);
  CHECK(along < 0.2);
  CHECK(turning < along - 0.04);
  CHECK(across == Approx(along).margin(0.01));
  CHECK(across_back == Approx(across).margin(1e-9));
  // Outside it, no preference at all.
  Sense out(kDir, kSpace, "C");
  Desirability d(kSpace);
  out.update({{5, 5, 0}, &none, &desc, 0.25});
  out.desirability(d);
  CHECK(!defuzzify(kSpace.var(1), d, 1, Defuzzifier::centroid).has_value());
}

TEST_CASE("FOLLOW: steers back toward the centerline and along the axis", "[behaviors]") {
  const PriorMap map = corridor_c(2);
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  Follow f(kDir, kSpace, "C", {20, 1});
  CHECK(recommend(f, {{2, 1.6, 0}, &none, &desc, 0.25}).turn_dps < -10);  // left of the line: turn right
  CHECK(recommend(f, {{2, 0.4, 0}, &none, &desc, 0.25}).turn_dps > 10);   // right of it: turn left
  const Out on = recommend(f, {{2, 1.0, 0}, &none, &desc, 0.25});
  CHECK(std::abs(on.turn_dps) < 2);
  CHECK(on.speed_mps > 0.25);
}

TEST_CASE("FOLLOW: on its line and along the corridor, goes fast, and 20 deg off it no faster than medium",
          "[behaviors]") {
  // A corridor 2 m wide along x; the way is toward x = 20. On the centerline and heading
  // along it, nothing in the way: FOLLOW's speed is "fast" (0.5 m/s), where it was held to
  // "medium" (0.3) and a floor's time limit, at 3 s a metre, was spent at doors and corners.
  // Turned 20 deg off the axis, it is "medium" again.
  const PriorMap map = corridor_c(2);
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  Follow f(kDir, kSpace, "C", {20, 1});
  CHECK(recommend(f, {{2, 1.0, 0}, &none, &desc, 0.25}).speed_mps > 0.45);
  const double angled = recommend(f, {{2, 1.0, deg_to_rad(20)}, &none, &desc, 0.25}).speed_mps;
  CHECK(angled < 0.35);
  CHECK(angled > 0.2);
}

TEST_CASE("FOLLOW: passes something standing on the centerline half-way between it and the wall", "[behaviors]") {
  CorridorC fx;
  Follow& f = fx.follow;
  const Pose2 on_line{2, 1.2, 0};
  CHECK(std::abs(recommend(f, fx.inputs(on_line, nullptr)).turn_dps) < 2);
  // A smoker 1.5 m ahead, a little left of the centerline: the grid has seen it a few times.
  // (A lone cell is a stray echo and moves no lane; a body fills a few.)
  const std::vector<SonarReading> smoker = front_of({0.0, 0.1, 0.2, 0.3});  // its front, a body's width
  const OccupancyGrid grid = grid_seeing(on_line, smoker);
  REQUIRE(grid.at({3.5, 1.35}) > 0.5);
  BehaviorInputs in = fx.inputs(on_line, &grid);
  CHECK(recommend(f, in).turn_dps < -10);    // the free side is the right: turn right
  CHECK(recommend(f, in).speed_mps < 0.35);  // passing, not "fast"
  // Once beside the free side's middle (between the wall and the smoker: the smoker's
  // cells grown by 0.35 m end at y = 0.85, the wall's bound is at 0.325), straight on.
  in.pose = {2, 0.59, 0};
  CHECK(std::abs(recommend(f, in).turn_dps) < 5);
  // A few centimetres left of it, toward the smoker, it closes in: no dead band while
  // passing, where those centimetres are the clearance.
  in.pose = {2, 0.66, 0};
  CHECK(recommend(f, in).turn_dps < -4);
  // Past it, the lane is the centerline again.
  in.pose = {5.0, 0.62, 0};
  CHECK(recommend(f, in).turn_dps > 10);
  // A lone stray echo on the centerline is not a smoker: the lane stays.
  const OccupancyGrid stray = grid_seeing(on_line, {smoker[1]});
  in.grid = &stray;
  in.pose = on_line;
  CHECK(std::abs(recommend(f, in).turn_dps) < 2);
}

TEST_CASE("FOLLOW: beside a person, takes the wide side rather than a slot without clearance", "[behaviors]") {
  CorridorC fx;
  Follow& f = fx.follow;
  // Someone 1.5 m ahead of x = 2, just right of the centerline (y 0.65-1.15): the slot to
  // the right wall is 0.65 m, the robot 0.5 m wide; the left side has 1.25 m.
  const OccupancyGrid grid = grid_seeing({2, 1.2, 0}, front_of({-0.55, -0.45, -0.35, -0.25, -0.15, -0.05}));
  REQUIRE(grid.at({3.55, 0.7}) > 0.5);
  // The robot keeps right (y = 0.45), where it was: it still steers for the left side.
  BehaviorInputs in = fx.inputs({2, 0.45, 0}, &grid);
  CHECK(recommend(f, in).turn_dps > 5);
}

TEST_CASE("FOLLOW: with no way past, keeps to the lane it had, not the centerline", "[behaviors]") {
  CorridorC fx;
  Follow& f = fx.follow;
  // A smoker 1.5 m ahead, a little left of the centerline: the lane is on the right.
  const Pose2 seen_from{2, 1.2, 0};
  const OccupancyGrid smoker = grid_seeing(seen_from, front_of({0.0, 0.1, 0.2, 0.3}));
  BehaviorInputs in = fx.inputs({2, 0.59, 0}, &smoker);
  CHECK(std::abs(recommend(f, in).turn_dps) < 5);
  // Then the grid has the whole width blocked ahead (people, a cart beside them, echoes
  // smeared by the cones), but for 0.4 m at either wall: no span fits, nor does the robot.
  // The lane stays where it was, beside the wall, rather than going back to the
  // centerline, into the middle of what blocks the way.
  std::vector<double> across;
  for (int k = -16; k <= 16; ++k) across.push_back(0.05 * k);
  std::vector<SonarReading> wall_of_echoes;
  for (double y : across) wall_of_echoes.push_back(front_of({y}).front());
  const OccupancyGrid blocked = grid_seeing(seen_from, wall_of_echoes);
  REQUIRE(blocked.at({3.55, 0.45}) > 0.5);
  REQUIRE(blocked.at({3.55, 1.95}) > 0.5);
  in.grid = &blocked;
  CHECK(std::abs(recommend(f, in).turn_dps) < 5);
}

TEST_CASE("FOLLOW: a person seen head-on takes the width of its face, not the strip beside it", "[behaviors]") {
  CorridorC fx;
  Follow& f = fx.follow;
  // The robot at y = 1.0, a little right of the centerline; 1.5 m ahead, a smoker's front
  // from y = 0.9 to 1.4, across the robot's line. The body goes on behind that face, away
  // from the robot along the beams: ahead, not sideways. The right side, 0.9 m from the
  // wall to the smoker, is the lane (the robot is 0.5 m wide). Taking each echo's body
  // sideways, off the robot's line, would close that side too: no lane, and the robot
  // would hold straight on, into the smoker.
  const OccupancyGrid smoker =
      grid_seeing({2, 1.0, 0}, front_of({-0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4}));
  REQUIRE(smoker.at({3.55, 0.95}) > 0.5);
  REQUIRE(smoker.at({3.55, 1.45}) > 0.5);
  BehaviorInputs in = fx.inputs({2, 1.0, 0}, &smoker);
  CHECK(recommend(f, in).turn_dps < -5);
}

TEST_CASE("FOLLOW: turned 60 deg off its way beside a person close ahead, it keeps to the lane past them",
          "[behaviors]") {
  // A person standing on the centerline, 1.5 m ahead of where the robot first sees it.
  // Sidestepping to the left of them, KEEP-OFF has turned the robot 60 deg to the right,
  // toward them. The lane is still the one beside them, on the left: FOLLOW turns back to
  // it. (Sought only within 50 deg of the corridor's way, the lane would be the
  // centerline, into the person.)
  CorridorC fx;
  Follow& f = fx.follow;
  const Pose2 on_line{2, 1.2, 0};
  const OccupancyGrid person = grid_seeing(on_line, front_of({-0.2, -0.1, 0.0, 0.1, 0.2}));
  REQUIRE(person.at({3.55, 1.25}) > 0.5);
  BehaviorInputs in = fx.inputs({2.3, 1.5, 0}, &person);
  CHECK(recommend(f, in).turn_dps > 5);  // the lane is on the left, beyond the person's grown cells
  in.pose = {2.6, 1.6, deg_to_rad(-60)};
  const double kept = recommend(f, in).turn_dps;
  CHECK(kept > 10);
  // With nothing close ahead, 60 deg off is turning into the corridor, not running along
  // it: no lane is sought there, and FOLLOW only eases the robot round.
  Follow g(kDir, kSpace, "C", {20, 1.2});
  const OccupancyGrid far = grid_seeing({4.5, 1.2, 0}, front_of({-0.2, -0.1, 0.0, 0.1, 0.2}));  // 3.4 m on
  REQUIRE(far.at({6.05, 1.25}) > 0.5);
  BehaviorInputs away = fx.inputs({2.3, 1.5, 0}, &far);
  recommend(g, away);
  away.pose = {2.6, 1.6, deg_to_rad(-60)};
  CHECK(recommend(g, away).turn_dps < kept - 5);
}

TEST_CASE("FOLLOW: with no lane of the clearance wanted, the middle of the widest gap", "[behaviors]") {
  CorridorC fx;
  Follow& f = fx.follow;
  // People 1.5 m ahead, their fronts from y = 0.5 to 1.7 (the grid's cells), each body
  // going on behind its face along the beam. Neither side has the robot's radius and 0.1 m
  // each side of it; only the left has room for the robot at all, and it is the lane, at
  // its middle, not the centerline into the people.
  const OccupancyGrid people =
      grid_seeing({2, 1.15, 0}, front_of({-0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5}));
  REQUIRE(people.at({3.55, 0.55}) > 0.5);
  REQUIRE(people.at({3.55, 1.65}) > 0.5);
  BehaviorInputs in = fx.inputs({2, 1.2, 0}, &people);
  CHECK(recommend(f, in).turn_dps > 10);
  // There, straight on.
  in.pose = {2, 2.04, 0};
  CHECK(std::abs(recommend(f, in).turn_dps) < 5);
}

TEST_CASE("KEEP-OFF: passing a person abreast, between it and a wall, does not ease off the wall into it",
          "[behaviors]") {
  PriorMap map;
  Descriptors desc(map);
  KeepOff k(kDir, kSpace);
  // A wall on the right, 0.4 m from the robot's edge, seen along its length; a person on
  // the left, abreast, 0.15 m off. Ahead, clear.
  const SensingMemory squeeze = memory_with({{0.4, -0.75}, {0.2, -0.66}, {0.0, -0.65}, {-0.1, -0.66}, {0.02, 0.4}});
  CHECK(recommend(k, {{0, 0, 0}, &squeeze, &desc, 0.25}).turn_dps <= 0.0);
  // The wall alone: the robot eases off it, to the left.
  const SensingMemory wall = memory_with({{0.4, -0.75}, {0.2, -0.66}, {0.0, -0.65}, {-0.1, -0.66}});
  CHECK(recommend(k, {{0, 0, 0}, &wall, &desc, 0.25}).turn_dps > 5);
}

TEST_CASE(
    "KEEP-OFF: squeezed between a wall and a person abreast, the wall seen ahead does not swerve it into the person",
    "[behaviors]") {
  PriorMap map;
  Descriptors desc(map);
  KeepOff k(kDir, kSpace);
  // A corridor wall on the right, parallel, 0.29 m from the robot's edge: the front-right
  // arc sees it ahead, obliquely, 0.6 m off. A person abreast on the left, 0.15 m off.
  // Both sides near: the robot keeps to the middle by the sides (away from the person),
  // rather than swerving from the wall ahead toward the person.
  std::vector<Vec2> pts;
  for (double x = -0.2; x <= 1.0; x += 0.1) pts.push_back({x, -0.535});
  pts.push_back({0.05, 0.4});
  const SensingMemory squeeze = memory_with(pts);
  const double turn = recommend(k, {{0, 0, 0}, &squeeze, &desc, 0.25}).turn_dps;
  CHECK(turn < 0);
  CHECK(turn > -45);  // eased off the person (smooth_right peaks at -30), not swerved
}

TEST_CASE("registry: every behavior a plan may name is built by name, and every rule file is one's",
          "[behaviors][registry]") {
  std::vector<std::string> files;
  for (const auto& t : behavior_types()) {
    BehaviorArgs args{kDir, kSpace, t.arg == BehaviorArg::none ? "" : "X", {1, 2}, [] { return Vec2(10, 0); }};
    const auto b = t.make(args);
    REQUIRE(b != nullptr);
    const std::string expected =
        t.arg == BehaviorArg::none ? t.name : (t.alias ? std::string("REACH") : std::string(t.name)) + "(X)";
    CHECK(b->name() == expected);
    files.push_back(b->rules().file());
  }
  CHECK(find_behavior_type("FOLLOW")->arg == BehaviorArg::corridor);
  CHECK(find_behavior_type("DANCE") == nullptr);
  CHECK(behavior_names_expected() ==
        "KEEP-OFF, STILL, FOLLOW(corridor), CROSS(door), SENSE(corridor), FIND(door), FACE(place), or REACH(place)");
  // No rule file of a behavior that cannot be named (terms.rules is the shared output terms).
  for (const auto& e : std::filesystem::directory_iterator(kDir)) {
    if (e.path().extension() != ".rules" || e.path().filename() == "terms.rules") continue;
    const bool used = std::any_of(files.begin(), files.end(), [&](const std::string& f) {
      return std::filesystem::path(f).filename() == e.path().filename();
    });
    CHECK(used);
  }
}

TEST_CASE("registry: a behavior's interface says where it heads, what it achieved, and shows its inputs",
          "[behaviors][registry]") {
  Follow f(kDir, kSpace, "C", {20, 1});
  FuzzyBehavior& b = f;
  REQUIRE(b.toward().has_value());
  b.set_toward({3, 4});
  CHECK(b.toward()->x() == 3);
  CHECK_FALSE(b.achieved().has_value());
  Reach r(kDir, kSpace, "P", {3, 0});
  CHECK(static_cast<FuzzyBehavior&>(r).achieved().has_value());
  CHECK_FALSE(static_cast<FuzzyBehavior&>(r).toward().has_value());
  // The debug view: every input and predicate of the rules, by name.
  const auto shown = b.debug();
  CHECK(shown.size() == f.rules().inputs().size() + f.rules().predicate_names().size());
  CHECK(std::any_of(shown.begin(), shown.end(), [](const auto& kv) { return kv.first == "lane_offset_m"; }));
}
