// Perception: walls, corridors and door gaps from echoes, in the robot frame.
#include "edi/behaviors/features.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace edi;
using namespace edi::behaviors;

namespace {
// Echo points along the line y = offset + x tan(angle), for x in [x0, x1], every 3 cm,
// with a deterministic 1 cm zig-zag as noise; `gap` removes [g0, g1].
void wall(std::deque<Vec2>& pts, double offset, double angle_deg, double x0, double x1, double g0 = 1e9,
          double g1 = 1e9) {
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
  const bool bent = raw.walls.empty() ||
                    std::abs(std::remainder(raw.walls[0].angle_rad, std::numbers::pi)) > deg_to_rad(3) ||
                    std::abs(raw.walls[0].rho_m) < 1.4 || raw.walls[0].support < w.support - 10;
  CHECK(bent);
}

TEST_CASE("features: scattered echoes give no walls", "[features]") {
  std::deque<Vec2> pts;
  for (int i = 0; i < 60; ++i)
    pts.push_back({std::cos(i * 2.4) * (1 + (i % 7) * 0.4), std::sin(i * 2.4) * (1 + (i % 5) * 0.5)});
  CHECK(extract_features(pts).walls.empty());
}

TEST_CASE("features: an echo or two past a door's width of nothing do not lengthen a wall", "[features]") {
  // A shelf's face, 2.5 m of echoes, and one stray echo in line with it a metre beyond its
  // end (a cone that caught the room's wall). As the wall's end, it would make the face a
  // metre longer than the map's shelf, and the localizer would move the robot along it to
  // fit.
  std::deque<Vec2> pts;
  wall(pts, 1.0, 0, -2.5, 0.0);
  pts.push_back({1.0, 1.0});
  const Percepts p = extract_features(pts);
  REQUIRE(p.walls.size() == 1);
  CHECK(std::max(p.walls[0].a.x(), p.walls[0].b.x()) < 0.05);
  CHECK(std::min(p.walls[0].a.x(), p.walls[0].b.x()) < -2.4);
  // Three beyond the gap are wall past a door: kept, and the gap is a door.
  for (const double x : {1.03, 1.06}) pts.push_back({x, 1.0});
  const Percepts q = extract_features(pts);
  REQUIRE(q.walls.size() == 1);
  CHECK(std::max(q.walls[0].a.x(), q.walls[0].b.x()) > 1.0);
  CHECK(q.doors.size() == 1);
}

TEST_CASE("features: echoes in line with a gap wider than any door are not one wall", "[features]") {
  // Seen from a doorway, a cart's face in the corridor and a shelf's end in the room
  // beyond line up, 2.4 m apart: fitted as one slanted wall, matched to the room's wall,
  // it would draw the robot's estimate off.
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

namespace {
// A robot driving down a corridor (walls y = 1.0 and y = -1.2, an end wall at x = 9), with
// a slow weave, its side sonars reading the nearest surface in their cones (plus a 1 cm
// zig-zag): one control cycle.
struct CorridorDrive {
  Pose2 pose{0, 0, 0};
  double weave = 0.004;
  int cycle = 0;
  static double range(const Vec2& from, double angle) {
    const Vec2 d{std::cos(angle), std::sin(angle)};
    double best = 5.0;
    if (d.y() > 1e-9) best = std::min(best, (1.0 - from.y()) / d.y());
    if (d.y() < -1e-9) best = std::min(best, (-1.2 - from.y()) / d.y());
    if (d.x() > 1e-9) best = std::min(best, (9.0 - from.x()) / d.x());
    return best;
  }
  Perception next() {
    Perception p;
    const double turn = weave * std::cos(cycle * 0.05);  // the weave: 4.6 degrees each way
    p.odometry = {0.03, 0.0, turn};
    pose = compose(pose, {0.03, 0.0, turn});
    for (const double deg : {65.0, 75.0, 90.0, 105.0, 115.0, -65.0, -75.0, -90.0, -105.0, -115.0}) {
      SonarReading r;
      r.mount_x_m = 0.2 * std::cos(deg_to_rad(deg));
      r.mount_y_m = 0.2 * std::sin(deg_to_rad(deg));
      r.angle_rad = deg_to_rad(deg);
      const Vec2 mount = pose.position() + rotate({r.mount_x_m, r.mount_y_m}, pose.theta_rad);
      double d = 5.0;  // the nearest surface in the 25 deg cone, as the engine's six rays find it
      for (int ray = 0; ray < 6; ++ray)
        d = std::min(d, range(mount, pose.theta_rad + r.angle_rad + deg_to_rad(25) * (ray / 5.0 - 0.5)));
      r.range_m = d < 5.0 ? d + ((cycle % 2) ? 0.01 : -0.01) : 5.0;
      p.sonar.push_back(r);
    }
    ++cycle;
    return p;
  }
};
}  // namespace

TEST_CASE("features: the vote kept across cycles counts what a vote of the kept echoes counts, through re-anchoring",
          "[features]") {
  // 240 cycles (7 m), weaving and askew, anchored on the robot and on the map's axis: the
  // memory lets echoes go, far ones leave the fit's range, and the vote is taken again
  // every metre. Each cycle the counts are those of the echoes in range, and every cell an
  // echo votes for is, in the robot frame, a line within half a cell of that echo.
  for (const Pose2& start : {Pose2{0, 0, 0}, Pose2{0, -0.8, deg_to_rad(15)}})
    for (const bool on_axis : {false, true}) {
      CAPTURE(start.y_m, on_axis);
      CorridorDrive drive{start, start.theta_rad == 0 ? 0.004 : 0.0};
      SensingMemory trail(300, deg_to_rad(65), deg_to_rad(115));
      WallVote vote(FeatureDef{.max_range_m = 1.25});  // (a short range: echoes also go out of it)
      int went_out = 0;
      for (int k = 0; k < 240; ++k) {
        trail.update(drive.next());
        if (on_axis)
          vote.update(trail, -start.theta_rad);
        else
          vote.update(trail);
        REQUIRE(vote.echoes().size() == trail.points().size());
        std::vector<std::int16_t> recount(vote.counts().size(), 0);
        double worst = 0;  // how far an echo is from the lines of the cells it votes for
        bool rows = true;  // each angle's cell in its row
        for (std::size_t i = 0; i < vote.echoes().size(); ++i) {
          const auto& e = vote.echoes()[i];
          const Vec2& q = trail.points()[i];
          REQUIRE((e.at - (trail.pose().position() + rotate(q, trail.pose().theta_rad))).norm() < 1e-9);
          REQUIRE(e.in == (q.norm() < 1.25));
          went_out += !e.in;
          if (!e.in) continue;
          for (int t = 0; t < WallVote::kThetaBins; ++t) {
            const std::int32_t c = e.cell[static_cast<std::size_t>(t)];
            ++recount[static_cast<std::size_t>(c)];
            rows = rows && c / vote.rho_bins() == t;
            const auto [normal, rho] = vote.line(t, c % vote.rho_bins());
            worst = std::max(worst, std::abs(q.dot(Vec2(std::cos(normal), std::sin(normal))) - rho));
          }
        }
        REQUIRE(rows);
        REQUIRE(recount == vote.counts());
        REQUIRE(worst <= WallVote::kRhoBin_m / 2 + 1e-9);
        REQUIRE(vote.robot().position().norm() <= WallVote::kReanchor_m);
      }
      CHECK(went_out > 0);
    }
}

TEST_CASE("features: a vote kept across cycles finds the corridor as a one-off vote does", "[features]") {
  // Both kinds of anchor (the robot's heading where the vote was taken, and the map's
  // axis), and a vote of the trail alone each cycle, against the corridor as it is: the
  // robot weaving down the middle, and crossing the corridor askew (then the walls come
  // nearer and go farther as it drives, and a vote taken a metre back is off by that).
  const Pose2 starts[] = {{0, 0, 0}, {0, -0.8, deg_to_rad(15)}};
  for (const Pose2& start : starts) {
    CAPTURE(start.y_m);
    CorridorDrive drive{start, start.theta_rad == 0 ? 0.004 : 0.0};
    SensingMemory trail(300, deg_to_rad(65), deg_to_rad(115));
    WallVote kept, on_axis;
    int seen[3] = {0, 0, 0};
    for (int k = 0; k < 200; ++k) {
      trail.update(drive.next());
      // (The trail's frame is where the robot started: the corridor's axis there is -start.)
      const Percepts p[3] = {extract_features(trail, kept), extract_features(trail, on_axis, -start.theta_rad),
                             extract_features(trail.points(), {}, &trail.beams(), &trail.origins())};
      if (k < 40) continue;  // (the trail fills)
      // The corridor in the robot frame: along -heading, its centerline (y = -0.1) on the right.
      const double heading = drive.pose.theta_rad, offset = -0.1 - drive.pose.y_m;
      for (int v = 0; v < 3; ++v) {
        if (!p[v].corridor) continue;
        ++seen[v];
        CHECK(p[v].corridor->width_m == Approx(2.2).margin(0.03));
        CHECK(p[v].corridor->axis_rad == Approx(-heading).margin(deg_to_rad(1)));
        CHECK(p[v].corridor->offset_m == Approx(offset).margin(0.03));
      }
    }
    // (Of 160 cycles: now and then the walls found are not the pair.)
    CHECK(seen[0] >= 155);
    CHECK(seen[1] >= 155);
    CHECK(seen[2] >= 155);
  }
}
