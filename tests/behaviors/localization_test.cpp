// Fuzzy self-localization: the shapes of Fig. 11, dead reckoning, and localizers from walls
// and doors (Figs. 12-13), on small maps.
#include "edi/behaviors/localization.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace edi;
using namespace edi::behaviors;

namespace {
// A corridor 20 m long along x, walls at y = 0 and y = 2.4, two doors on the top wall.
ApproximateMap corridor(double d1_x = 6, double d2_x = 14) {
  PriorMap m;
  m.size = {20, 4};
  m.walls.push_back({{0, 0}, {20, 0}, 0.15});
  m.walls.push_back({{0, 2.4}, {20, 2.4}, 0.15});
  MapDoor a;
  a.id = "D1";
  a.at = {d1_x, 2.4};
  a.wall_angle_rad = 0;
  MapDoor b = a;
  b.id = "D2";
  b.at = {d2_x, 2.4};
  m.doors = {a, b};
  return ApproximateMap::from(m, 0.05);
}
// The corridor's two walls and nothing else, the top one ending at x = `top_end`, the map
// `uncertainty_m` out.
ApproximateMap walls_only(double top_end, double uncertainty_m) {
  PriorMap m;
  m.size = {20, 4};
  m.walls.push_back({{0, 0}, {20, 0}, 0.15});
  m.walls.push_back({{0, 2.4}, {top_end, 2.4}, 0.15});
  return ApproximateMap::from(m, uncertainty_m);
}
Belief at(double x, double y, double th, double ex = 0, double ey = 0, double eth = 0) {
  Belief b;
  b.kind = ex > 0 || ey > 0 ? Belief::Kind::uncertain : Belief::Kind::exact;
  b.pose = {x, y, th};
  b.sigma_x_m = ex;
  b.sigma_y_m = ey;
  b.sigma_theta_rad = eth;
  return b;
}
Belief ignorance() {
  Belief b;
  b.kind = Belief::Kind::ignorance;
  return b;
}
// The right-hand wall as the robot (heading +x) sees it at distance d: a line along x.
WallPercept wall_right(double d, double len = 3) {
  WallPercept w;
  w.angle_rad = 0;
  w.rho_m = -d;
  w.a = {-len / 2, -d};
  w.b = {len / 2, -d};
  w.support = 30;
  return w;
}
// A door on the left, at `ahead` metres along.
DoorPercept door_left(double ahead, double d) { return {{ahead, d}, 0.0, 0.9}; }
// A localizer: cells within the boxes at 1, elsewhere `floor`.
GridLocation::Localizer boxes(const GridLocation& g, std::vector<Rect> rs, float floor) {
  auto l = g.blank_localizer(floor);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      for (const auto& r : rs)
        if (r.contains(g.cell_center(i, j))) l.h[static_cast<std::size_t>(j * g.nx() + i)] = 1.0f;
  return l;
}
}  // namespace

TEST_CASE("localization: the shapes of Fig. 11 and their intersections", "[localization]") {
  LocalizationDef def;
  const auto map = corridor();
  // (a) crisp, (b) vague, (c) imprecise, (d) ambiguous, (e) unreliable, (f) combined.
  GridLocation g(map, ignorance(), def);
  CHECK(g.estimate().vacuous);
  GridLocation crisp = g;
  crisp.fuse(boxes(g, {{4.95, 1.05, 5.15, 1.25}}, 0.0f));
  CHECK(crisp.membership({5.05, 1.15, 0}) == Approx(1.0));
  CHECK(crisp.membership({6, 1.15, 0}) < 0.05);
  GridLocation imprecise = g;
  imprecise.fuse(boxes(g, {{4, 0.5, 7, 2}}, 0.0f));
  CHECK(imprecise.modes() == 1);
  CHECK(imprecise.estimate().half_x_m > 1.2);
  GridLocation ambiguous = g;
  ambiguous.fuse(boxes(g, {{4, 0.5, 5, 2}, {12, 0.5, 13, 2}}, 0.0f));
  CHECK(ambiguous.modes() == 2);
  GridLocation unreliable = g;
  unreliable.fuse(boxes(g, {{4, 0.5, 5, 2}}, 0.6f));
  CHECK(unreliable.membership({15, 1, 0}) == Approx(0.6).margin(0.01));  // elsewhere still possible
  CHECK(unreliable.membership({4.5, 1, 0}) == Approx(1.0));
  GridLocation combined = g;
  combined.fuse(boxes(g, {{4, 0.5, 5, 2}, {12, 0.5, 13, 2}}, 0.4f));
  CHECK(combined.modes() == 2);
  CHECK(combined.membership({9, 1, 0}) == Approx(0.4).margin(0.01));
  // Intersections: ambiguous ∧ imprecise keeps the one place both allow.
  ambiguous.fuse(boxes(g, {{4, 0.5, 7, 2}}, 0.0f));
  CHECK(ambiguous.modes() == 1);
  CHECK(ambiguous.estimate().pose.x_m == Approx(4.5).margin(0.2));
  // Unreliable ∧ crisp is the crisp place.
  unreliable.fuse(boxes(g, {{4.35, 1.05, 4.55, 1.25}}, 0.0f));
  CHECK(unreliable.estimate().pose.x_m == Approx(4.45).margin(0.11));
  CHECK(unreliable.estimate().half_x_m < 0.2);
  // A localizer that contradicts every possible pose is not used (the wall of boxes the
  // map does not have).
  GridLocation c2 = crisp;
  c2.fuse(boxes(g, {{15, 0.5, 16, 2}}, 0.01f));
  CHECK(c2.membership({5.05, 1.15, 0}) == Approx(1.0));
}

TEST_CASE("localization: dead reckoning shifts H and widens it", "[localization]") {
  LocalizationDef def;
  GridLocation g(corridor(), at(2, 1.2, 0), def);
  const double w0 = g.estimate().half_x_m;
  for (int k = 0; k < 100; ++k) g.predict({0.05, 0, 0});  // 5 m ahead
  CHECK(g.estimate().pose.x_m == Approx(7).margin(0.15));
  CHECK(g.estimate().pose.y_m == Approx(1.2).margin(0.15));
  CHECK(g.estimate().half_x_m > w0);
  const double tw0 = g.estimate().half_theta_rad;
  for (int k = 0; k < 30; ++k) g.predict({0, 0, 0.05});  // turning on the spot
  CHECK(g.estimate().pose.theta_rad == Approx(1.5).margin(0.01));
  CHECK(g.estimate().half_theta_rad > tw0);
}

TEST_CASE("localization: a wall narrows the location across it, a door along (Fig. 13)", "[localization]") {
  LocalizationDef def;
  // Well localized across the corridor... no: uncertain both ways, 1.5 m along and 0.6 across.
  GridLocation g(corridor(), at(6.4, 1.0, 0, 1.5, 0.6, deg_to_rad(5)), def);
  const auto e0 = g.estimate();
  Percepts p;
  p.walls.push_back(wall_right(1.2));  // the robot is truly at y = 1.2
  g.observe(p);
  const auto e1 = g.estimate();
  CHECK(e1.half_y_m < e0.half_y_m);
  CHECK(e1.pose.y_m == Approx(1.2).margin(0.15));
  CHECK(e1.half_x_m == Approx(e0.half_x_m).margin(0.25));  // along the wall: no news
  // A door on the left, 0.4 m ahead: the robot is at x = 5.6 (D1 at 6).
  Percepts q;
  q.doors.push_back(door_left(0.4, 1.2));
  g.observe(q);
  const auto e2 = g.estimate();
  CHECK(e2.half_x_m < 0.6 * e1.half_x_m);
  CHECK(e2.pose.x_m == Approx(5.6).margin(0.25));
}

TEST_CASE("localization: a door matching two doors is ambiguous, a second percept resolves it", "[localization]") {
  LocalizationDef def;
  // Doors 3 m apart; somewhere in the middle of the corridor, heading +x; truly beside D1.
  GridLocation g(corridor(8.5, 11.5), at(10, 1.2, 0, 3, 0.3, deg_to_rad(5)), def);
  Percepts p;
  p.walls.push_back(wall_right(1.2));
  p.doors.push_back(door_left(0, 1.2));
  g.observe(p);
  CHECK(g.modes() == 2);  // at D1 or at D2
  CHECK(g.membership({8.5, 1.2, 0}) > 0.8);
  CHECK(g.membership({11.5, 1.2, 0}) > 0.8);
  for (int k = 0; k < 40; ++k) g.predict({0.05, 0, 0});  // 2 m on: x = 10.5 or 13.5
  // The right wall seen from 2 m behind to 8 m ahead: past D2 that would run 1.5 m beyond
  // the corridor's end at x = 20.
  Percepts r;
  WallPercept w = wall_right(1.2);
  w.a = {-2, -1.2};
  w.b = {8, -1.2};
  r.walls.push_back(w);
  g.observe(r);
  CHECK(g.modes() == 1);
  CHECK(g.estimate().pose.x_m == Approx(10.5).margin(0.3));
}

TEST_CASE("localization: the triangular variant narrows X, Y and Θ the same way", "[localization]") {
  LocalizationDef def;
  def.kind = LocalizationDef::Kind::triangular;
  TriangularLocation t(corridor(), at(6.4, 1.0, 0, 1.5, 0.6, deg_to_rad(5)), def);
  const double wy = t.y().l + t.y().r, wx = t.x().l + t.x().r;
  Percepts p;
  p.walls.push_back(wall_right(1.2));
  t.observe(p);
  CHECK(t.y().l + t.y().r < wy);
  CHECK(t.y().c == Approx(1.2).margin(0.15));
  Percepts q;
  q.doors.push_back(door_left(0.4, 1.2));
  t.observe(q);
  CHECK(t.x().l + t.x().r < wx);
  CHECK(t.x().c == Approx(5.6).margin(0.3));
  CHECK(t.membership({5.6, 1.2, 0}) > 0.5);
  // Intersection of two triangles: the peak where the inner slopes cross.
  TriangularLocation::Tri a{0, 1, 1};
  const double h = TriangularLocation::intersect(a, {1, 1, 1});
  CHECK(h == Approx(0.5));
  CHECK(a.c == Approx(0.5));
  CHECK(a.l == Approx(0.5));
  CHECK(a.r == Approx(0.5));
}

TEST_CASE("localization: one wall the map lacks, seen for seconds, is not H wrong, two are", "[localization]") {
  LocalizationDef def;
  // Across the corridor, ahead: no map wall runs that way, so no pose H allows fits it (a
  // cart's side seen from a doorway).
  auto across = [](double ahead) {
    WallPercept w;
    w.angle_rad = std::numbers::pi / 2;  // 1.6 m: used
    w.rho_m = -ahead;
    w.a = {ahead, -0.8};
    w.b = {ahead, 0.8};
    w.support = 30;
    return w;
  };
  // (Once back at ignorance, the next cycle fits the walls anew: watch every cycle.)
  auto ever_vacuous = [](GridLocation& g, const Percepts& p, int cycles) {
    bool was = false;
    for (int k = 0; k < cycles; ++k) g.observe(p), was = was || g.estimate().vacuous;
    return was;
  };
  GridLocation one(corridor(), at(4, 1.2, 0), def);
  Percepts p;
  p.walls.push_back(across(1.0));
  CHECK_FALSE(ever_vacuous(one, p, 60));  // six seconds
  CHECK(one.estimate().pose.x_m == Approx(4).margin(0.2));
  // Two different walls that fit nowhere, for three seconds: the robot is not where H says.
  GridLocation two(corridor(), at(4, 1.2, 0), def);
  p.walls.push_back(across(2.5));
  CHECK(ever_vacuous(two, p, 31));
}

TEST_CASE("localization: a row of things before a wall does not pull H onto the wall", "[localization]") {
  LocalizationDef def;
  // Truly at y = 1.2, H 0.35 m either way across (as after weaving round people).
  GridLocation g(corridor(), at(6, 1.2, 0, 1.0, 0.35, deg_to_rad(5)), def);
  // On the left, 0.4 m off: a cart and people standing along the corridor, 0.725 m nearer
  // than the wall's face (at 1.125 m). As the wall, it would put the robot at y = 1.925,
  // where H and the wall's band overlap only up to about 0.56: too little to be the wall.
  WallPercept row;
  row.angle_rad = 0;
  row.rho_m = 0.4;
  row.a = {-1.2, 0.4};
  row.b = {1.2, 0.4};
  row.support = 30;
  Percepts p;
  p.walls.push_back(row);
  for (int k = 0; k < 10; ++k) g.observe(p);
  CHECK(g.estimate().pose.y_m == Approx(1.2).margin(0.12));
  // The wall itself, where H expects it, still narrows H across: 0.5 m off, it was as
  // possible as H's edge allowed, and is less so now.
  const Pose2 off{6, 1.7, 0};
  CHECK(g.membership(off) == Approx(0.5).margin(0.01));
  Percepts q;
  q.walls.push_back(wall_right(1.2 - 0.075));
  g.observe(q);
  CHECK(g.membership(off) < 0.45);
  CHECK(g.estimate().pose.y_m == Approx(1.2).margin(0.12));
}

TEST_CASE("localization: a row of things seen with the far wall across is not both walls", "[localization]") {
  LocalizationDef def;
  // A map whose walls may each be 0.3 m off (the coffee run's): a wall's band is 0.8 m
  // wide, and H, 0.5 m either way across, overlaps the band of a percept that would put
  // the robot 0.8 m away. Truly at y = 1.0. On the left, 0.5 m off, people and a cart
  // along the corridor; as the top wall (face at 2.325) they put the robot at 1.825.
  const ApproximateMap map = walls_only(20, 0.3);
  WallPercept row;
  row.angle_rad = 0;
  row.rho_m = 0.5;
  row.a = {-1.2, 0.5};
  row.b = {1.2, 0.5};
  row.support = 30;
  // Seen alone, the row is fused (H's edge and the band's overlap): H is drawn across.
  {
    GridLocation g(map, at(6, 1.0, 0, 1.0, 0.5, deg_to_rad(5)), def);
    Percepts p;
    p.walls.push_back(row);
    g.observe(p);
    REQUIRE(g.estimate().pose.y_m > 1.2);
  }
  // Seen with the bottom wall 0.925 m off on the right, where H has it: the two put the
  // robot 0.825 m apart, more than two walls each up to 0.3 m off do (0.4 m). The row is
  // left out, the wall is fused.
  GridLocation g(map, at(6, 1.0, 0, 1.0, 0.5, deg_to_rad(5)), def);
  Percepts p;
  p.walls.push_back(row);
  p.walls.push_back(wall_right(0.925));
  for (int k = 0; k < 5; ++k) g.observe(p);
  CHECK(g.estimate().pose.y_m == Approx(1.0).margin(0.1));
  // The other way round (the wall first in the list) the same.
  GridLocation h(map, at(6, 1.0, 0, 1.0, 0.5, deg_to_rad(5)), def);
  std::swap(p.walls[0], p.walls[1]);
  for (int k = 0; k < 5; ++k) h.observe(p);
  CHECK(h.estimate().pose.y_m == Approx(1.0).margin(0.1));
}

TEST_CASE("localization: a line 20 deg off the wall seen with it is not a wall of the map", "[localization]") {
  LocalizationDef def;
  // The coffee run's map (walls each up to 0.3 m off); truly at y = 1.0 heading along the
  // corridor, H 0.5 m either way across and 5 deg round. On the left a line through a
  // smoker's face and a cart's corner to the top wall: 20 deg off the corridor, 1.8 m long.
  const ApproximateMap map = walls_only(20, 0.3);
  WallPercept slant;
  const double a = std::atan2(0.63, 1.75);
  slant.angle_rad = a;
  slant.rho_m = 1.1 * std::cos(a);
  slant.a = {0.0, 1.1};
  slant.b = {1.75, 1.73};
  slant.support = 40;
  const auto pulled = [](const GridLocation& g) {
    return std::abs(g.estimate().pose.y_m - 1.0) > 0.15 || std::abs(rad_to_deg(g.estimate().pose.theta_rad)) > 3.0;
  };
  // Seen alone it is matched to the top wall, and draws H across or round.
  {
    GridLocation g(map, at(6, 1.0, 0, 1.0, 0.5, deg_to_rad(5)), def);
    Percepts p;
    p.walls.push_back(slant);
    for (int k = 0; k < 5; ++k) g.observe(p);
    REQUIRE(pulled(g));
  }
  // Seen with the bottom wall, straight along the corridor, 0.925 m off on the right: the
  // two put the robot only 0.3 m apart across (within what two walls 0.3 m off may), but
  // they are 20 deg apart where the map's walls are parallel. The line is left out, in
  // either order.
  for (int order = 0; order < 2; ++order) {
    GridLocation g(map, at(6, 1.0, 0, 1.0, 0.5, deg_to_rad(5)), def);
    Percepts p;
    p.walls.push_back(slant);
    p.walls.push_back(wall_right(0.925));
    if (order == 1) std::swap(p.walls[0], p.walls[1]);
    for (int k = 0; k < 5; ++k) g.observe(p);
    CHECK_FALSE(pulled(g));
  }
}

TEST_CASE("localization: H carried off the floor starts again from ignorance", "[localization]") {
  LocalizationDef def;
  // 1 m from the corridor's end, driven on by dead reckoning: nowhere H allows is on the
  // floor (a wrong mode carried through a wall does this). 1.5 m on, H is in the grid's
  // margin round the floor; 3 m on, off the grid.
  for (const double metres : {1.5, 3.0}) {
    GridLocation g(corridor(), at(19, 1.2, 0), def);
    for (int k = 0; k < static_cast<int>(metres / 0.05); ++k) g.predict({0.05, 0, 0});
    CHECK(g.estimate().vacuous);
    CHECK(g.estimate().reliability == 0);
  }
  // Driven 0.5 m on, H is still on the floor.
  GridLocation g(corridor(), at(19, 1.2, 0), def);
  for (int k = 0; k < 10; ++k) g.predict({0.05, 0, 0});
  CHECK_FALSE(g.estimate().vacuous);
  CHECK(g.estimate().pose.x_m == Approx(19.5).margin(0.15));
}

TEST_CASE("localization: a wall percept counts as long as its echoes less the cone's footprint", "[localization]") {
  // A cart's face seen in passing is a streak of echoes longer than the face by what the
  // cone covers at that distance. Taken for a wall, it drew H 0.8 m off (coffee_run).
  LocalizationDef def;
  def.sonar_cone_rad = deg_to_rad(25);  // a footprint of 0.53 m at 1.2 m: half of it is taken off
  const Belief prior = at(6.4, 1.0, 0, 1.5, 0.6, deg_to_rad(5));
  GridLocation g(corridor(), prior, def);
  const double h0 = g.estimate().half_y_m;
  Percepts streak;
  streak.walls.push_back(wall_right(1.2, 1.6));  // 1.6 m of echoes: 1.33 m of surface
  g.observe(streak);
  CHECK(g.estimate().half_y_m == Approx(h0));
  Percepts wall;
  wall.walls.push_back(wall_right(1.2, 2.0));  // 1.73 m of surface
  g.observe(wall);
  CHECK(g.estimate().half_y_m < h0);
  // Without the cone known, the streak is taken at its length, and used.
  GridLocation bare(corridor(), prior, LocalizationDef{});
  bare.observe(streak);
  CHECK(bare.estimate().half_y_m < h0);
}

TEST_CASE("localization: while tracking, a wall seen may run past the map's wall end by the cone's smear",
          "[localization]") {
  // A shelf's face ends at x = 4 (the map's wall y = 2.4 stops there); the robot, at x = 3,
  // sees it on its left with echoes to 1.9 m ahead: the last beams' cones grazed the end.
  // As far as the echoes go, the wall would reach 0.9 m past the shelf's end, more than
  // the slack allows, and H would be clipped back along it, though the robot is where it
  // believes (coffee_run: the library's shelf, at the side door, half a metre).
  const ApproximateMap map = walls_only(4, 0.05);
  WallPercept shelf;
  shelf.angle_rad = 0;
  shelf.rho_m = 1.125;
  shelf.a = {-2.0, 1.125};
  shelf.b = {1.9, 1.125};
  shelf.support = 60;
  Percepts p;
  p.walls.push_back(shelf);
  auto after = [&](double cone_deg) {
    LocalizationDef def;
    def.sonar_cone_rad = deg_to_rad(cone_deg);
    GridLocation g(map, at(3.0, 1.2, 0, 0.25, 0.1, deg_to_rad(3)), def);
    for (int k = 0; k < 5; ++k) g.observe(p);
    return g.estimate().pose.x_m;
  };
  CHECK(after(25) == Approx(3.0).margin(0.1));
  // Without the cone's smear, the echoes' extent is the wall's: H is drawn back.
  CHECK(after(0) < 2.85);
}

namespace {
// A rectangular room 8 x 5 m, its walls listed in `order` (a permutation of 0..3).
ApproximateMap room(const std::vector<int>& order) {
  const Vec2 c[4] = {{0, 0}, {8, 0}, {8, 5}, {0, 5}};
  PriorMap m;
  m.size = {8, 5};
  for (const int k : order) m.walls.push_back({c[k], c[(k + 1) % 4], 0.15});
  return ApproximateMap::from(m, 0.05);
}
}  // namespace

TEST_CASE("localization: from ignorance, which wall the map lists first does not choose the heading",
          "[localization][symmetry]") {
  // A wall seen 1.2 m on the right, then another 2 m ahead: in a rectangle each fits several
  // walls of the map, at headings a quarter turn apart. Where two fit a cell about as well,
  // the cell keeps no heading from either; so H is the same whatever order the map lists
  // its walls in (a mirrored floor lists them the other way round).
  LocalizationDef def;
  GridLocation a(room({0, 1, 2, 3}), ignorance(), def), b(room({3, 2, 1, 0}), ignorance(), def);
  WallPercept ahead;
  ahead.angle_rad = std::numbers::pi / 2;
  ahead.rho_m = -2.0;
  ahead.a = {2.0, -1.5};
  ahead.b = {2.0, 1.5};
  ahead.support = 30;
  for (auto* g : {&a, &b}) {
    Percepts p;
    p.walls = {wall_right(1.2)};
    g->observe(p);
    p.walls = {ahead};
    g->observe(p);
  }
  int differ = 0, possible = 0;
  for (double x = 0.3; x < 8; x += 0.2)
    for (double y = 0.3; y < 5; y += 0.2)
      for (int k = 0; k < 24; ++k) {
        const Pose2 pose{x, y, k * std::numbers::pi / 12};
        const double ma = a.membership(pose), mb = b.membership(pose);
        if (std::abs(ma - mb) > 1e-6) ++differ;
        if (ma > 0.5) ++possible;
      }
  CHECK(differ == 0);
  CHECK(possible > 0);
}

TEST_CASE("localization: headings apart, each cell moves its own way at the speed driven", "[localization]") {
  // A location whose heading is known only within 40 deg moves cell by cell, each by its own
  // heading. Driven 3 m at 45 deg in 5 cm steps, its estimate moves 3 m at 45 deg: a cell's
  // motion of less than a cell is kept, not rounded away (which lost every diagonal step) or
  // up to a whole cell (which doubled a step along the grid).
  LocalizationDef def;
  const auto map = walls_only(20, 0.05);
  GridLocation g(map, at(4, 1.2, std::numbers::pi / 4, 0.3, 0.3, deg_to_rad(40)), def);
  const Pose2 start = g.estimate().pose;
  for (int k = 0; k < 60; ++k) g.predict({0.05, 0.0, 0.0});
  const Vec2 moved = g.estimate().pose.position() - start.position();
  CHECK(moved.norm() == Approx(3.0).margin(0.35));
  CHECK(std::atan2(moved.y(), moved.x()) == Approx(std::numbers::pi / 4).margin(0.12));
}
