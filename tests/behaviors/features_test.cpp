// Perception: walls, corridors and door gaps from echoes, in the robot frame.
#include "edi/behaviors/features.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace edi;
using namespace edi::behaviors;

namespace {
// Echo points along the line y = offset + x tan(angle), for x in [x0, x1], every 3 cm,
// with a deterministic 1 cm zig-zag as noise; `gap` removes [g0, g1].
void wall(std::deque<Vec2>& pts, double offset, double angle_deg, double x0, double x1, double g0 = 1e9, double g1 = 1e9) {
  int k = 0;
  for (double x = x0; x <= x1; x += 0.03, ++k) {
    if (x > g0 && x < g1) continue;
    pts.push_back({x, offset + x * std::tan(deg_to_rad(angle_deg)) + ((k % 2) ? 0.01 : -0.01)});
  }
}
}  // namespace

TEST_CASE("features: two parallel walls around the robot are a corridor", "[features]") {
  //   ---------------------  y = +0.7   (5 deg askew)
  //          robot ->
  //   ---------------------  y = -1.1
  std::deque<Vec2> pts;
  wall(pts, 0.7, 5, -2, 2);
  wall(pts, -1.1, 5, -2, 2);
  const Percepts p = extract_features(pts);
  REQUIRE(p.walls.size() >= 2);
  REQUIRE(p.corridor);
  const double c = std::cos(deg_to_rad(5));
  CHECK(rad_to_deg(p.corridor->axis_rad) == Approx(5).margin(0.5));
  CHECK(p.corridor->width_m == Approx(1.8 * c).margin(0.03));
  CHECK(p.corridor->offset_m == Approx(-0.2 * c).margin(0.03));  // the centerline is on the right
}

TEST_CASE("features: no echoes yet, no features (and no vote over an empty set: make test-asan)", "[features]") {
  const Percepts p = extract_features(std::deque<Vec2>{});
  CHECK(p.walls.empty());
  CHECK_FALSE(p.corridor);
  CHECK(p.doors.empty());
}

TEST_CASE("features: one wall is not a corridor, nor are walls on the same side", "[features]") {
  std::deque<Vec2> one;
  wall(one, 1.0, 0, -2, 2);
  CHECK_FALSE(extract_features(one).corridor);
  std::deque<Vec2> same_side;
  wall(same_side, 1.0, 0, -2, 2);
  wall(same_side, 2.5, 0, -2, 2);
  CHECK_FALSE(extract_features(same_side).corridor);
}

TEST_CASE("features: a gap of door width in a wall is a door opening", "[features]") {
  std::deque<Vec2> pts;
  wall(pts, 1.0, 0, -2.5, 2.5, 0.3, 1.2);  // a 0.9 m opening centred at x = 0.75
  const Percepts p = extract_features(pts);
  REQUIRE(p.doors.size() == 1);
  CHECK(p.doors[0].center.x() == Approx(0.75).margin(0.05));
  CHECK(p.doors[0].center.y() == Approx(1.0).margin(0.03));
  CHECK(p.doors[0].width_m == Approx(0.9).margin(0.07));
}

TEST_CASE("features: with the beams known, a gap is a door only if a beam went through it", "[features]") {
  std::deque<Vec2> pts;
  wall(pts, 1.0, 0, -2.5, 2.5, 0.3, 1.2);
  // Beams that all echoed off the wall, none in the gap: the robot looked elsewhere there
  // (it was turning), or a passer-by hid it. No door.
  std::deque<Segment> beams;
  for (const Vec2& p : pts) beams.push_back({{0, 0}, p});
  CHECK(extract_features(pts, {}, &beams).doors.empty());
  // One beam through the middle of the gap, on into the room behind: an opening.
  beams.push_back({{0, 0}, {2.6, 3.5}});  // crosses y = 1 at x = 0.74
  REQUIRE(extract_features(pts, {}, &beams).doors.size() == 1);
  // A beam that ends short of the wall's line shows nothing about the gap.
  beams.back() = {{0, 0}, {0.75, 0.9}};
  CHECK(extract_features(pts, {}, &beams).doors.empty());
}

TEST_CASE("features: a wall seen by a turning robot is put back where the cones saw it", "[features]") {
  // The wall y = 1.5; a side transducer 0.2 m off the robot's centre sweeps from 80 to 140
  // deg as the robot turns. Each 25 deg cone returns the range of its edge nearest the
  // wall's normal, put on its axis: the farther the sweep goes askew, the nearer the echo.
  std::deque<Vec2> pts, origins;
  const double half_cone = deg_to_rad(12.5);
  for (double deg = 80; deg <= 140; deg += 0.5) {
    const double a = deg_to_rad(deg);
    const Vec2 mount = 0.2 * Vec2(std::cos(a), std::sin(a)), axis{std::cos(a), std::sin(a)};
    const double incidence = std::abs(a - std::numbers::pi / 2);
    const double r = (1.5 - mount.y()) / std::cos(std::max(0.0, incidence - half_cone));
    pts.push_back(mount + r * axis), origins.push_back(mount);
  }
  FeatureDef def;
  def.inlier_m = 0.05;
  const Percepts fixed = extract_features(pts, def, nullptr, &origins);
  REQUIRE_FALSE(fixed.walls.empty());
  const auto& w = fixed.walls[0];
  CHECK(std::abs(std::remainder(w.angle_rad, std::numbers::pi)) < deg_to_rad(1));
  CHECK(std::abs(w.rho_m) == Approx(1.5).margin(0.02));
  // Taken on their axes, the echoes bend away: no wall fits them within 5 cm as well, or
  // the one that does is askew or nearer.
  const Percepts raw = extract_features(pts, def);
  const bool bent = raw.walls.empty() || std::abs(std::remainder(raw.walls[0].angle_rad, std::numbers::pi)) > deg_to_rad(3) ||
                    std::abs(raw.walls[0].rho_m) < 1.4 || raw.walls[0].support < w.support - 10;
  CHECK(bent);
}

TEST_CASE("features: scattered echoes give no walls", "[features]") {
  std::deque<Vec2> pts;
  for (int i = 0; i < 60; ++i) pts.push_back({std::cos(i * 2.4) * (1 + (i % 7) * 0.4), std::sin(i * 2.4) * (1 + (i % 5) * 0.5)});
  CHECK(extract_features(pts).walls.empty());
}

TEST_CASE("features: echoes in line with a gap wider than any door are not one wall", "[features]") {
  // Seen from a doorway, a cart's face in the corridor and a shelf's end in the room
  // beyond line up, 2.4 m apart: fitted as one wall, it drew the robot's estimate 0.6 m
  // off (coffee_run, map errors, seed 2).
  //   ============          ======   y = 1   (1.2 m, a gap of 2.4 m, 0.7 m)
  //          robot ->
  std::deque<Vec2> pts;
  wall(pts, 1.0, 0, -2.5, 1.8, -1.3, 1.1);
  const Percepts p = extract_features(pts);
  REQUIRE(p.walls.size() == 1);
  const WallPercept& w = p.walls[0];
  CHECK((w.b - w.a).norm() == Approx(1.2).margin(0.05));
  CHECK(std::max(w.a.x(), w.b.x()) < -1.2);
  CHECK(w.rho_m == Approx(1.0).margin(0.02));
  // With a door's width between them, they are one wall with a door in it.
  std::deque<Vec2> door;
  wall(door, 1.0, 0, -2.5, 1.8, -1.3, -0.3);
  const Percepts q = extract_features(door);
  REQUIRE(q.walls.size() == 1);
  CHECK((q.walls[0].b - q.walls[0].a).norm() == Approx(4.3).margin(0.05));
  CHECK(q.doors.size() == 1);
}
