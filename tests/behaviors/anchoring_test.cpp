// Descriptors start from the map and are anchored to matching percepts.
#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/sensing_memory.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace edi;
using namespace edi::behaviors;

namespace {
PriorMap corridor_map() {
  PriorMap m;
  m.places.push_back({"Corr-1", PlaceKind::corridor, {0, 2.5, 20, 4.5}, 0.0});  // the map is 0.5 m off
  m.doors.push_back({"D", {10, 4.5}, 0.9, 0.0, DoorState::open, true, {10, 4.5}, {10, 4.5}, {}});
  return m;
}
}  // namespace

TEST_CASE("anchoring: a matching corridor percept moves the descriptor onto it", "[anchoring]") {
  Descriptors d(corridor_map());
  REQUIRE(d.corridor("Corr-1"));
  CHECK(d.anchored("Corr-1") == 0.0);
  Percepts p;
  p.corridor = CorridorPercept{0.0, -0.5, 2.0, 50};  // the true centerline is 0.5 m to the right
  d.anchor(p, {5, 3.5, 0});
  const auto* c = d.corridor("Corr-1");
  CHECK(c->point.y() == Approx(3.0));
  CHECK(d.anchored("Corr-1") == 1.0);
}

TEST_CASE("anchoring: anchored(X) holds for 3 cycles without percepts, then decays", "[anchoring]") {
  Descriptors d(corridor_map());
  Percepts seen;
  seen.corridor = CorridorPercept{0.0, -0.5, 2.0, 50};
  d.anchor(seen, {5, 3.5, 0});
  for (int i = 0; i < 3; ++i) d.anchor({}, {5, 3.5, 0});
  CHECK(d.anchored("Corr-1") == 1.0);
  for (int i = 0; i < 10; ++i) d.anchor({}, {5, 3.5, 0});
  CHECK(d.anchored("Corr-1") == Approx(1.0 - 10 * 0.025));
}

TEST_CASE("anchoring: a percept that does not match is ignored", "[anchoring]") {
  Descriptors d(corridor_map());
  Percepts p;
  p.corridor = CorridorPercept{deg_to_rad(60), 0.0, 2.0, 50};  // a crossing corridor
  d.anchor(p, {5, 3.5, 0});
  CHECK(d.anchored("Corr-1") == 0.0);
  CHECK(d.corridor("Corr-1")->point.y() == Approx(3.5));
}

TEST_CASE("anchoring: with the pose known, an askew corridor percept does not drag the descriptor", "[anchoring]") {
  // A wall fitted over a row of smokers and a cart, 4 deg off the corridor's walls: taken
  // one cycle after another it would turn the descriptor a little more each time.
  Percepts askew;
  askew.corridor = CorridorPercept{deg_to_rad(4), -0.5, 2.0, 50};
  Descriptors blind(corridor_map());
  for (int i = 0; i < 5; ++i) blind.anchor(askew, {5, 3.5, 0});
  CHECK(rad_to_deg(blind.corridor("Corr-1")->axis_rad) == Approx(4).margin(0.01));  // no pose known: taken
  // Self-localization knows the heading within 1 deg and the position within 0.3 m.
  const Descriptors::PoseKnown known{deg_to_rad(1), 0.3};
  Descriptors d(corridor_map());
  for (int i = 0; i < 5; ++i) d.anchor(askew, {5, 3.5, 0}, known);
  CHECK(d.corridor("Corr-1")->axis_rad == 0.0);
  CHECK(d.anchored("Corr-1") == 0.0);
  // A straight percept within what H allows is taken.
  Percepts straight;
  straight.corridor = CorridorPercept{deg_to_rad(1), -0.5, 2.0, 50};
  d.anchor(straight, {5, 3.5, 0}, known);
  CHECK(d.anchored("Corr-1") == 1.0);
  CHECK(d.corridor("Corr-1")->point.y() == Approx(3.0).margin(0.01));
}

TEST_CASE("anchoring: one wall alone holds the centerline across, without anchoring the corridor", "[anchoring]") {
  // The robot at y 3.3; its right-hand wall seen 1.0 m off, along 2.5 m: at y 2.3, where the
  // map's corridor (y 2.5 to 4.5) has it at 2.5. The far wall is hidden.
  const auto wall = [](double y, double from, double to) {
    WallPercept w;
    w.a = {from, y};
    w.b = {to, y};
    w.angle_rad = 0.0;
    w.rho_m = y;
    w.support = 20;
    return w;
  };
  Descriptors d(corridor_map());
  Percepts right;
  right.walls.push_back(wall(-1.0, -1.0, 1.5));
  d.anchor(right, {5, 3.3, 0});
  CHECK(d.corridor("Corr-1")->point.y() == Approx(3.3));  // half the corridor's width off the wall
  CHECK(d.anchored("Corr-1") == 0.0);                     // SENSE still looks for the corridor
  // A line 0.6 m before the far wall (a row of smokers and a cart) is not that wall, and a
  // stretch of wall 1 m long is too little to go by.
  Descriptors e(corridor_map());
  Percepts row;
  row.walls.push_back(wall(0.6, -1.0, 1.5));
  row.walls.push_back(wall(-1.0, 0.0, 1.0));
  e.anchor(row, {5, 3.3, 0});
  CHECK(e.corridor("Corr-1")->point.y() == Approx(3.5));
}

TEST_CASE("anchoring: a door is anchored to the opening seen near it", "[anchoring]") {
  Descriptors d(corridor_map());
  Percepts p;
  p.doors.push_back({{4.6, 1.0}, 0.0, 0.9});  // robot frame: ahead-left, 0.4 m from where the map has it
  d.anchor(p, {5, 3.5, 0});
  CHECK(d.anchored("D") == 1.0);
  CHECK(d.door("D")->center.x() == Approx(9.6));
}

TEST_CASE("sensing memory: a fixed point stays fixed as the robot moves", "[memory]") {
  SensingMemory m(50);
  Perception p;
  SonarReading r;
  r.angle_rad = 0;  // a point 2 m ahead
  r.mount_x_m = 0.25;
  r.range_m = 1.75;
  r.max_range_m = 5;
  p.sonar.push_back(r);
  m.update(p);
  Perception move;
  move.odometry = {0.5, 0.0, std::numbers::pi / 2};  // forward 0.5 m, then facing left
  m.update(move);
  REQUIRE(m.points().size() == 1);
  CHECK(m.points()[0].x() == Approx(0.0).margin(1e-9));
  CHECK(m.points()[0].y() == Approx(-1.5));  // now on the right
}

TEST_CASE("sensing memory: keeps only the last N echoes", "[memory]") {
  SensingMemory m(5);
  Perception p;
  for (int i = 0; i < 8; ++i) {
    SonarReading r;
    r.range_m = 1.0 + i;
    r.max_range_m = 10;
    p.sonar.push_back(r);
  }
  m.update(p);
  CHECK(m.points().size() == 5);
  CHECK(m.points().front().x() == Approx(4.0));
}

TEST_CASE("occupancy grid: echoes mark cells occupied, the beam before them free", "[memory]") {
  OccupancyGrid g;
  std::vector<SonarReading> ring(1);
  ring[0].range_m = 2.0;
  ring[0].max_range_m = 5;
  for (int i = 0; i < 5; ++i) g.update({0, 0, 0}, ring);
  CHECK(g.at({2.05, 0.0}) > 0.5);
  CHECK(g.at({1.0, 0.0}) == 0.0);
  CHECK(g.occupied().size() >= 1);
}

namespace {
// A wall along x, `left` m to the robot's left, with an echo every 5 cm over 4 m.
WallPercept wall_on_left(double left) {
  WallPercept w;
  w.angle_rad = 0;
  w.rho_m = left;
  w.support = 40;
  for (double a = -2; a <= 2; a += 0.05) w.along.push_back(a);
  w.a = {-2, left};
  w.b = {2, left};
  return w;
}
}  // namespace

namespace {
// Anchors the same percepts `cycles` times from the same pose: what a robot standing there
// sees for as many control cycles.
void anchor_for(Descriptors& d, const Percepts& p, const Pose2& at, int cycles) {
  for (int k = 0; k < cycles; ++k) d.anchor(p, at);
}
}  // namespace

TEST_CASE("anchoring: wall where the map has a door is a door seen closed, when it lasts", "[anchoring]") {
  // The robot at (10, 3.5) facing +x: the door's wall is 1 m to the left, along x.
  Percepts p;
  WallPercept w = wall_on_left(1.0);
  p.walls.push_back(w);
  // Wall across the opening for half a second is a person walking through it (a crosser
  // takes about that), not a leaf: the door is believed closed past one half only after a
  // second of it. A single cycle's evidence had sent robots round open doors.
  Descriptors brief(corridor_map()), lasting(corridor_map());
  anchor_for(brief, p, {10, 3.5, 0}, 5);
  CHECK(brief.closed("D") < 0.5);
  anchor_for(lasting, p, {10, 3.5, 0}, 11);
  CHECK(lasting.closed("D") > 0.5);
  anchor_for(lasting, p, {10, 3.5, 0}, 20);
  CHECK(lasting.closed("D") == 1.0);
  // An opening there instead: not closed.
  Descriptors open(corridor_map());
  w.along.clear();
  for (double a = -2; a <= 2; a += 0.05)
    if (std::abs(a) > 0.45) w.along.push_back(a);
  p.walls[0] = w;
  anchor_for(open, p, {10, 3.5, 0}, 30);
  CHECK(open.closed("D") == 0.0);
}

TEST_CASE("anchoring: a person in one side of an open doorway is not its door seen closed", "[anchoring]") {
  // The door D (0.9 m, at x = 10) 1 m to the robot's left. Echoes of the wall either side,
  // of a person standing in the left part of the opening (to 0.1 m short of its middle), and
  // of the right jamb's corner smeared 0.3 m in: there are echoes on both sides of the
  // opening's middle, as a leaf's would be, but a quarter of a metre of it is bare, where
  // the person is not. A leaf leaves no such gap.
  Percepts p;
  WallPercept w = wall_on_left(1.0);
  w.along.clear();
  for (double a = -2; a <= 2; a += 0.05)
    if (std::abs(a) > 0.45) w.along.push_back(a);
  for (double a : {-0.4, -0.34, -0.28, -0.22, -0.19, -0.16, -0.13, -0.10, 0.16, 0.18, 0.20, 0.22, 0.3, 0.4})
    w.along.push_back(a);
  std::sort(w.along.begin(), w.along.end());
  p.walls.push_back(w);
  Descriptors d(corridor_map());
  anchor_for(d, p, {10, 3.5, 0}, 20);
  CHECK(d.closed("D") == 0.0);
}

TEST_CASE("anchoring: an open door seen from across the room is not seen closed", "[anchoring]") {
  // From 2.5 m a sonar's cone is 1.1 m wide where it meets the wall: the echoes off an
  // open door's jambs are placed on the beams' axes, across the whole of its 0.9 m opening,
  // as a leaf's would be. Nothing there tells a leaf from a gap; from 1 m, it does.
  Percepts p;
  WallPercept w = wall_on_left(2.5);
  p.walls.push_back(w);
  Descriptors far(corridor_map());
  anchor_for(far, p, {10, 2.0, 0}, 20);
  CHECK(far.closed("D") == 0.0);
  p.walls[0] = wall_on_left(1.0);
  Descriptors near(corridor_map());
  anchor_for(near, p, {10, 3.5, 0}, 20);
  CHECK(near.closed("D") == 1.0);
}

TEST_CASE("anchoring: a closed door's leaf is sought as far off the map's wall as the map may be", "[anchoring]") {
  // The door's wall seen 1.4 m to the left where the map has it 1 m off: the map's wall is
  // 0.4 m out (map errors of 0.3 m, and the estimate's).
  Percepts p;
  p.walls.push_back(wall_on_left(1.4));
  // With the default tolerance, it is another wall.
  Descriptors strict(corridor_map());
  anchor_for(strict, p, {10, 3.5, 0}, 20);
  CHECK(strict.closed("D") == 0.0);
  // With the map declared 0.3 m uncertain, the leaf is there.
  AnchoringDef def;
  def.door.leaf_offset_m += 0.3;
  Descriptors loose(corridor_map(), def);
  anchor_for(loose, p, {10, 3.5, 0}, 20);
  CHECK(loose.closed("D") == 1.0);
  // A wall 1 m beyond the map's (the corridor's other side, say) is still not the door's.
  p.walls[0] = wall_on_left(2.0);
  Descriptors far(corridor_map(), def);
  anchor_for(far, p, {10, 3.5, 0}, 20);
  CHECK(far.closed("D") == 0.0);
}

TEST_CASE("anchoring: a spot inside a corridor moves across with it, not along, and only near the robot",
          "[anchoring]") {
  PriorMap m = corridor_map();
  m.places.push_back({"End", PlaceKind::spot, {17.5, 3.0, 18.5, 4.0}, 0.0});  // on the map's centerline
  Descriptors d(m);
  Percepts p;
  p.corridor = CorridorPercept{0.0, -0.5, 2.0, 50};  // the true centerline is 0.5 m lower
  // Far from it (13 m), a corridor anchored here says nothing of where the spot is.
  d.anchor(p, {5, 3.5, 0});
  CHECK(d.place("End")->rect.center().y() == Approx(3.5).margin(1e-6));
  for (int i = 0; i < 100; ++i) {
    // Jitter the perceived axis as real percepts do; the spot must not creep along.
    p.corridor->axis_rad = deg_to_rad((i % 2) ? 2.0 : -2.0);
    d.anchor(p, {15.5, 3.5, 0});
  }
  p.corridor->axis_rad = 0.0;
  d.anchor(p, {15.5, 3.5, 0});
  const Vec2 c = d.place("End")->rect.center();
  CHECK(c.y() == Approx(3.0).margin(1e-6));
  CHECK(c.x() == Approx(18.0).margin(1e-6));
}

namespace {
SonarReading cone_beam(double angle_rad, double range_m) {
  SonarReading r;
  r.angle_rad = angle_rad;
  r.range_m = range_m;
  r.max_range_m = 5;
  return r;
}
}  // namespace

TEST_CASE("occupancy grid: nothing in the cone was nearer than the echo, off its axis too", "[memory]") {
  // A cone that grazed a person 2.5 m ahead put its echo on its axis, 0.44 m to the side
  // of him: a smeared cell. A later beam, its axis 9 deg off that cell (inside its 25 deg
  // cone), echoes off a wall 4 m away: nothing was within that cone nearer than 4 m. Taking
  // its misses along its axis only, the smeared cell would stand, and FOLLOW would see the
  // person 0.4 m wider than he is, on the side where the wider lane is.
  const Pose2 at{0, 0, 0};
  const double cone = 0.436;
  const Vec2 smear{2.5, 0.0};
  auto run = [&](double cone_rad) {
    OccupancyGrid g(OccupancyGrid::Def{.cone_rad = cone_rad});
    for (int k = 0; k < 3; ++k) g.update(at, {cone_beam(0.0, 2.5)});
    const double before = g.at(smear);
    for (int k = 0; k < 6; ++k) g.update(at, {cone_beam(0.35 * cone, 4.0)});
    return std::pair{before, g.at(smear)};
  };
  const auto [axis_before, axis_after] = run(0.0);
  const auto [cone_before, cone_after] = run(cone);
  CHECK(axis_before > 0.5);
  CHECK(cone_before > 0.5);
  CHECK(axis_after > 0.5);  // along the axis only: it stands
  CHECK(cone_after < 0.5);  // through the cone: cleared
  // The wall the later beam hit is a hit either way.
  OccupancyGrid g(OccupancyGrid::Def{.cone_rad = cone});
  for (int k = 0; k < 3; ++k) g.update(at, {cone_beam(0.35 * cone, 4.0)});
  CHECK(g.at(Vec2(4.0 * std::cos(0.35 * cone), 4.0 * std::sin(0.35 * cone))) > 0.5);
}

TEST_CASE("anchoring: inside a corridor across from its walls as anchored, along from the map's ends", "[anchoring]") {
  // The map's corridor is y 2.5-4.5; the walls were anchored 0.5 m lower (centerline y 3.0,
  // 2 m wide). At y = 2.3 the robot is outside the map's rectangle but 0.3 m inside the
  // walls; at y = 4.3 it is 0.2 m inside the map's rectangle: whichever is further in.
  Descriptors d(corridor_map());
  Percepts p;
  p.corridor = CorridorPercept{0.0, -0.5, 2.0, 50};
  d.anchor(p, {5, 3.5, 0});
  const auto& c = *d.corridor("Corr-1");
  CHECK(corridor_depth(c, {5, 2.3}) == Approx(0.3));
  CHECK(depth_in(c.area, {5, 2.3}) == Approx(-0.2));
  CHECK(corridor_depth(c, {5, 4.3}) == Approx(0.2));
  CHECK(corridor_depth(c, {0.4, 3.0}) == Approx(0.4));  // along: the map's end at x = 0
  CHECK(corridor_depth(c, {-0.5, 3.0}) < 0);
}

TEST_CASE("anchoring: a door's way into a long corridor, from near its end, askew as anchored", "[anchoring]") {
  // A corridor 30 m long (y 7..9.4) and an office below it, through a door at x = 3 on the
  // corridor's wall y = 7. The corridor's middle is 12 m along the wall and 1.2 m across
  // it. The door anchored 6 deg askew either way: its normal into the corridor still points
  // up (into the office, down), as it does with the door as mapped.
  const MapDoor md{"D", {3, 7}, 1.0, 0.0, DoorState::open, true, {3, 7}, {3, 7}, {}};
  const Rect corridor{0, 7, 30, 9.4}, office{0, 0, 6, 7};
  for (const double askew : {-6.0, 0.0, 6.0}) {
    INFO("anchored " << askew << " deg off the map's wall");
    DoorDescriptor d;
    d.center = md.at;
    d.wall_angle_rad = deg_to_rad(askew);
    CHECK(door_normal_into(d, md, corridor).y() > 0.99);
    CHECK(door_normal_into(d, md, office).y() < -0.99);
    // And the way a wall's direction is written (a wall drawn the other way round): the same.
    d.wall_angle_rad = deg_to_rad(askew + 180.0);
    CHECK(door_normal_into(d, md, corridor).y() > 0.99);
  }
}
