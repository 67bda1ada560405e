// CROSS alone: lining up with a door, the opening the grid shows, the side it leads to.
#include "behaviors/cross.hpp"
#include "behavior_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::behaviors;
using namespace edi::behaviors::test_support;

TEST_CASE("CROSS: lines up in front of an off-axis door, then goes through", "[behaviors]") {
  PriorMap map;
  map.doors.push_back(
      {"D", {5, 0}, 0.9, deg_to_rad(90), DoorState::open, true, {5, 0}, {5, 0}, {}});  // a door in a wall along y
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  Cross c(kDir, kSpace, "D");
  // Robot 3 m before the door, 1 m to the side, facing the wall: it must angle toward the axis.
  const Out o = recommend(c, {{2, 1, 0}, &none, &desc, 0.25});
  CHECK(o.turn_dps < -5);
  const Out on_axis = recommend(c, {{4, 0, 0}, &none, &desc, 0.25});
  CHECK(std::abs(on_axis.turn_dps) < 2);
  CHECK(on_axis.speed_mps > 0.1);
}

TEST_CASE("CROSS: a door well to one side is neared at the wall's distance, not slanting in to the wall",
          "[behaviors]") {
  // Down a corridor's middle, a metre before the door's wall and 1.2 m short of the door,
  // heading along the wall toward it. Slanting in to the axis half-way to the door put the
  // robot 0.25 m off the wall before it was abreast: the side sonars then saw the door
  // (the map had it 0.3 m off), CROSS turned in, and KEEP-OFF, the wall beside it, turned
  // it back along the wall, past the door and back for a minute. Kept at the wall's
  // distance until nearly abreast, it turns in with the wall a metre away. Both sides alike.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  Cross from_left(kDir, kSpace, "D"), from_right(kDir, kSpace, "D");
  const Out l = recommend(from_left, {{4.0, 1.2, deg_to_rad(-90)}, &none, &desc, 0.25});
  const Out r = recommend(from_right, {{4.0, -1.2, deg_to_rad(90)}, &none, &desc, 0.25});
  CHECK(l.turn_dps > 1);   // easing toward the door's side ...
  CHECK(l.turn_dps < 12);  // ... not slanting in to the wall
  CHECK(l.speed_mps > 0.1);
  CHECK(r.turn_dps == Approx(-l.turn_dps).margin(0.5));
  CHECK(r.speed_mps == Approx(l.speed_mps).margin(0.01));
}

TEST_CASE("CROSS: across a corridor to a door in its far wall at medium speed, slow near the door", "[behaviors]") {
  // On the door's axis, facing it: 2.5 m off (the far side of a corridor) nothing needs a
  // doorway's care, and crawling there at the doorway's speed cost the time a route allows;
  // within a metre, slow (the jambs, a person in the opening).
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  Cross far(kDir, kSpace, "D"), near(kDir, kSpace, "D");
  const Out o_far = recommend(far, {{2.5, 0, 0}, &none, &desc, 0.25});
  const Out o_near = recommend(near, {{4.1, 0, 0}, &none, &desc, 0.25});
  CHECK(o_far.speed_mps > 0.25);
  CHECK(o_near.speed_mps > 0.1);
  CHECK(o_near.speed_mps < 0.2);
}

TEST_CASE("CROSS: close before the door and a little off its axis, aims on ahead, not back", "[behaviors]") {
  // 0.37 m before the door, 0.15 m to its side, facing through. The point on the axis it
  // lines up on is ahead of it, not 0.3 m before the door (beside the robot, 65 deg to its
  // right): turning to that, it would stop, turn away and pace the doorway's front.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  Cross c(kDir, kSpace, "D");
  const Out o = recommend(c, {{4.63, 0.15, 0}, &none, &desc, 0.25});
  CHECK(o.speed_mps > 0.02);
  CHECK(o.turn_dps < -2);   // easing onto the axis ...
  CHECK(o.turn_dps > -30);  // ... not turning hard toward a point beside it
}

namespace {
// A grid that has seen, from `at`, the wall x = wall_x with an opening from y = lo to hi.
OccupancyGrid seen_wall(const Pose2& at, double wall_x, double lo, double hi) {
  OccupancyGrid grid;
  std::vector<SonarReading> wall;
  const double d = wall_x - at.x_m;
  for (double y = -1.4; y < 1.4; y += 0.05) {
    if (y > lo && y < hi) continue;
    SonarReading r;
    r.angle_rad = std::atan2(y - at.y_m, d);
    r.range_m = std::hypot(d, y - at.y_m);
    r.max_range_m = 5;
    wall.push_back(r);
  }
  for (int k = 0; k < 4; ++k) grid.update(at, wall);
  return grid;
}
}  // namespace

TEST_CASE("CROSS: aims through the opening the grid shows, not where the map put the door", "[behaviors]") {
  // The map has the door at y = 0 in the wall x = 5; the jambs the sonars see are at
  // y = -0.85 and y = 0.05: the opening is centred 0.4 m to the right.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  const Pose2 before{4, 0, 0};
  const OccupancyGrid grid = seen_wall(before, 5.0, -0.9, 0.05);  // wall either side of the true opening
  Cross blind(kDir, kSpace, "D"), seeing(kDir, kSpace, "D");
  CHECK(std::abs(recommend(blind, {before, &none, &desc, 0.25}).turn_dps) < 2);          // on the map's axis
  CHECK(recommend(seeing, {before, &none, &desc, 0.25, nullptr, &grid}).turn_dps < -5);  // toward the real opening
  // Turned toward it past 50 deg off the door's axis, the jambs are no longer looked for:
  // the opening stays where the grid showed it. Above it and facing down to it, the robot
  // keeps turning toward it, not back to the map's place for the door (where it once
  // turned back and forth across 50 deg, and stayed).
  const Pose2 above{4.55, 0.1, deg_to_rad(-55)};
  const double to_map = recommend(blind, {above, &none, &desc, 0.25, nullptr, &grid}).turn_dps;
  const double to_seen = recommend(seeing, {above, &none, &desc, 0.25, nullptr, &grid}).turn_dps;
  CHECK(to_map > 5);   // the map's door, at y = 0, is on its left
  CHECK(to_seen < 1);  // the opening it saw, at y = -0.4: straight on or to its right, not left
}

TEST_CASE("CROSS: finds the opening on a wall 0.4 m beyond where the descriptor has it", "[behaviors]") {
  // The map has the door at (5, 0); the wall the sonars see is at x = 5.4 (the map's error
  // and the estimate's, on the same side), its opening centred at y = -0.35. Sought only
  // 0.25 m either side of the descriptor's line, no jamb was found, and the robot aimed at
  // the map's door, into the real wall beside the opening (the side door, coffee_run).
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  const Pose2 before{4, 0, 0};
  const OccupancyGrid grid = seen_wall(before, 5.4, -0.8, 0.1);
  Cross blind(kDir, kSpace, "D"), seeing(kDir, kSpace, "D");
  CHECK(std::abs(recommend(blind, {before, &none, &desc, 0.25}).turn_dps) < 2);
  CHECK(recommend(seeing, {before, &none, &desc, 0.25, nullptr, &grid}).turn_dps < -5);
}

TEST_CASE("CROSS: in the doorway, keeps to the opening it saw rather than the map's door", "[behaviors]") {
  // The opening the grid showed is centred at y = -0.4, the map's door at y = 0. In the
  // doorway (where the jambs are beside the robot and no longer sought), the robot on the
  // opening's axis goes straight on; going back to the map's door there would turn it into
  // the jamb.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  const Pose2 before{4, -0.4, 0}, in_doorway{4.95, -0.4, 0};
  const OccupancyGrid grid = seen_wall(before, 5.0, -0.85, 0.05);
  Cross c(kDir, kSpace, "D");
  recommend(c, {before, &none, &desc, 0.25, nullptr, &grid});
  CHECK(std::abs(recommend(c, {in_doorway, &none, &desc, 0.25, nullptr, &grid}).turn_dps) < 2);
  Cross fresh(kDir, kSpace, "D");  // never saw the opening: the map's door, on its left
  CHECK(recommend(fresh, {in_doorway, &none, &desc, 0.25, nullptr, &grid}).turn_dps > 5);
}

TEST_CASE("CROSS: out of context for a blink in the doorway, it goes on the way it was going", "[behaviors]") {
  // Just past the door's line, in() wavers and the plan's CROSS drops out of context for a
  // cycle. Picking its side afresh there, CROSS would take the side the robot has just come
  // from for the one to leave, and take it back out of the doorway. Only out of context for
  // 3 s is the side forgotten.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  Cross c(kDir, kSpace, "D");
  c.set_context(1.0);
  recommend(c, {{4, 0, 0}, &none, &desc, 0.25});  // before the door: through means +x
  const Pose2 past{5.05, 0, 0};
  c.set_context(0.0);
  c.set_context(1.0);
  const Out on = recommend(c, {past, &none, &desc, 0.25});
  CHECK(std::abs(on.turn_dps) < 2);
  CHECK(on.speed_mps > 0.05);
  for (int k = 0; k < Cross::kForgetCycles; ++k) c.set_context(0.0);
  c.set_context(1.0);
  CHECK(std::abs(recommend(c, {past, &none, &desc, 0.25}).turn_dps) > 20);  // forgotten: back through, behind it
}

TEST_CASE("CROSS: goes through toward the area its step leads into, whichever side of the door's line it was first on",
          "[behaviors]") {
  // The door D at (5, 0) in a wall along y. CROSS first runs with the robot at (8, 3):
  // beyond the door's line, but (as on a floor where the door is on a branch's side wall
  // and the robot comes down the main corridor) not in the room there. It then comes round
  // to (4, 0), before the door, facing it. Left to the door's line, CROSS takes the first
  // side for the one it came from and aims back, behind the robot; told by its step that
  // the crossing leads into the area at (7, 0), it aims ahead, through the door.
  Descriptors desc(door_at_5());
  const SensingMemory none = memory_with({});
  for (const bool told : {false, true}) {
    INFO((told ? "told where the crossing leads" : "left to the door's line"));
    Cross c(kDir, kSpace, "D");
    c.set_context(1.0);
    if (told) c.set_toward({7, 0});
    recommend(c, {{8, 3, 0}, &none, &desc, 0.25});
    const Out at = recommend(c, {{4, 0, 0}, &none, &desc, 0.25});
    if (told) {
      CHECK(std::abs(at.turn_dps) < 2);
      CHECK(at.speed_mps > 0.05);
    } else {
      CHECK(std::abs(at.turn_dps) > 20);
    }
  }
}

TEST_CASE(
    "CROSS: told it leads into a long corridor, goes through into it, with the door's line seen a few degrees off",
    "[behaviors]") {
  // The door D at (5, 0), its wall along y but seen 7 deg off. Beyond it, a corridor from
  // x = 5 to 7 that runs 19 m down the door's wall: its middle, (6, -9), lies on the robot's
  // side of the door's tilted line. Told that the crossing leads to the corridor's middle,
  // CROSS takes the side the robot is on for the one beyond and aims back at itself; told
  // the point just inside the corridor, abreast of the door, it goes straight through.
  PriorMap map;
  map.doors.push_back({"D", {5, 0}, 0.9, deg_to_rad(97), DoorState::open, true, {5, 0}, {5, 0}, {}});
  Descriptors desc(map);
  const SensingMemory none = memory_with({});
  const Rect corridor{5, -19, 7, 1};
  CHECK(just_inside(corridor, {5, 0}).isApprox(Vec2(5.5, 0)));
  for (const bool middle : {true, false}) {
    INFO((middle ? "told the corridor's middle" : "told the point just inside it"));
    Cross c(kDir, kSpace, "D");
    c.set_context(1.0);
    c.set_toward(middle ? corridor.center() : just_inside(corridor, {5, 0}));
    const Out at = recommend(c, {{4, 0, 0}, &none, &desc, 0.25});
    if (middle) {
      CHECK(std::abs(at.turn_dps) > 20);
    } else {
      CHECK(std::abs(at.turn_dps) < 10);  // onto the door's axis, 7 deg off the robot's heading
      CHECK(at.speed_mps > 0.05);
    }
  }
}

TEST_CASE("just_inside: a crossing leads just inside its area, abreast of the door, whichever edge the door is on",
          "[behaviors]") {
  const Rect room{0, 0, 4, 3};
  CHECK(just_inside(room, {0, 1}).isApprox(Vec2(0.5, 1)));       // on the left edge
  CHECK(just_inside(room, {4.1, 2}).isApprox(Vec2(3.5, 2)));     // the map has it 0.1 m out
  CHECK(just_inside(room, {2, 2.9}).isApprox(Vec2(2, 2.5)));     // 0.1 m in from the top
  CHECK(just_inside(room, {1, 0}, 2.0).isApprox(Vec2(1, 1.5)));  // never past the middle
}
