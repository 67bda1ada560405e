// The sonar model against known geometry. Readings are noise-free unless stated.
#include "edi/engine/sonar.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <box2d/box2d.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace edi;
using namespace edi::engine;

namespace {

const char* kOneBeam = R"("sonar": {"layout": [{"angle_deg": 0}], "noise_m": 0, "noise_rel": 0, "cone_deg": 10)";

edi::SonarReading fire_once(World& w) {
  auto& sonar = w.sonars.get(w.robot());
  return fire_sonar_ring(w, sonar, w.bodies.get(w.robot()).body, w.level().robot.radius_m).at(0);
}

std::string beam(const std::string& more) { return std::string(kOneBeam) + more + "}"; }

}  // namespace

TEST_CASE("sonar: a straight wall ahead is hit at its true range", "[sonar]") {
  //  robot (r = 0.25) at x = 2 facing +x; the wall's inner face is at x = 6 - 0.075.
  World w(test::level_from_json(test::room_json(6, 6, 2, 3, 0, beam(""))), {1, false});
  const auto r = fire_once(w);
  REQUIRE(r.has_echo());
  CHECK(r.range_m == Approx(6.0 - 0.075 - 2.25).margin(0.005));
}

TEST_CASE("sonar: a wall more oblique than specular_deg loses its echo", "[sonar]") {
  // A wall through (17, 15) at 20 deg to the beam: incidence 70 deg (65..75 across the cone).
  const double c = std::cos(deg_to_rad(20)), s = std::sin(deg_to_rad(20));
  const std::string wall = R"({"points": [[)" + std::to_string(17 - 3 * c) + ", " + std::to_string(15 - 3 * s) +
                           "], [" + std::to_string(17 + 3 * c) + ", " + std::to_string(15 + 3 * s) + "]]}";
  auto level_json = [&](int specular) {
    std::string j = test::room_json(30, 30, 15, 15, 0, beam(", \"specular_deg\": " + std::to_string(specular)));
    return j.insert(j.find("\"closed\": true}") + 15, ", " + wall);
  };
  World steep(test::level_from_json(level_json(60)), {1, false});
  const auto lost = fire_once(steep);
  CHECK_FALSE(lost.has_echo());
  CHECK(lost.range_m == Approx(5.0));

  World tolerant(test::level_from_json(level_json(80)), {1, false});
  const auto seen = fire_once(tolerant);
  REQUIRE(seen.has_echo());
  // The nearest of the three rays is the one at -5 deg, meeting the wall's face at 25 deg.
  const double nearest = (1.75 * std::sin(deg_to_rad(20)) - 0.075) / std::sin(deg_to_rad(25));
  CHECK(seen.range_m == Approx(nearest).margin(0.01));
}

TEST_CASE("sonar: the cone reports the nearest of its rays", "[sonar]") {
  // A thin post 2 m away, 9 deg off the axis: inside a 25 deg cone, outside a 1 deg one.
  const double px = 15.25 + 2.0 * std::cos(deg_to_rad(9)), py = 15 + 2.0 * std::sin(deg_to_rad(9));
  const std::string post = R"("furniture": [{"shape": "circle", "center": [)" + std::to_string(px) + ", " +
                           std::to_string(py) + R"(], "radius": 0.1}])";
  auto make = [&](int cone) {
    std::string robot = R"("sonar": {"layout": [{"angle_deg": 0}], "noise_m": 0, "noise_rel": 0, "cone_deg": )" +
                        std::to_string(cone) + "}";
    return test::level_from_json(test::room_json(30, 30, 15, 15, 0, robot, post));
  };
  World wide(make(25), {1, false});
  const auto r = fire_once(wide);
  REQUIRE(r.has_echo());
  CHECK(r.range_m > 1.8);
  CHECK(r.range_m < 2.0);

  World narrow(make(1), {1, false});
  CHECK_FALSE(fire_once(narrow).has_echo());
}

TEST_CASE("sonar: people are seen", "[sonar]") {
  World w(test::level_from_json(test::room_json(30, 30, 15, 15, 0, beam(""), R"("people": [{"at": [17, 15]}])")),
          {1, false});
  const auto r = fire_once(w);
  REQUIRE(r.has_echo());
  CHECK(r.range_m == Approx(17 - 0.25 - 15.25).margin(0.01));
}

namespace {
// A 10 x 6 room split by a wall at x = 5 with a 1.2 m door at (5, 3).
Level split_room(const std::string& door_state, double range_m) {
  std::string j =
      test::room_json(10, 6, 2, 3, 0, beam(", \"range_m\": " + std::to_string(range_m)),
                      R"("doors": [{"id": "D", "at": [5, 3], "width": 1.2, "state": ")" + door_state + "\"}]");
  const auto at = j.find("\"closed\": true}");
  j.insert(at + 15, R"(, {"points": [[5, 0], [5, 6]]})");
  return test::level_from_json(j);
}
}  // namespace

TEST_CASE("sonar: a closed door is seen as a leaf in the gap", "[sonar]") {
  World w(split_room("closed", 9), {1, false});
  const auto r = fire_once(w);
  REQUIRE(r.has_echo());
  CHECK(r.range_m == Approx(5 - 0.045 - 2.25).margin(0.01));
}

TEST_CASE("sonar: an open door's gap lets the rays through to the wall behind", "[sonar]") {
  World w(split_room("open", 9), {1, false});
  const auto r = fire_once(w);
  REQUIRE(r.has_echo());
  CHECK(r.range_m == Approx(10 - 0.075 - 2.25).margin(0.01));
}

TEST_CASE("sonar: noise is a constant plus a part proportional to range", "[sonar]") {
  const std::string robot =
      R"("sonar": {"layout": [{"angle_deg": 0}], "noise_m": 0.02, "noise_rel": 0.02, "cone_deg": 10})";
  World w(test::level_from_json(test::room_json(6, 6, 2, 3, 0, robot)), {7, false});
  double sum = 0, sum2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double r = fire_once(w).range_m;
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(mean == Approx(3.675).margin(0.01));
  CHECK(sd == Approx(0.02 + 0.02 * 3.675).epsilon(0.2));
}

TEST_CASE("sonar: the ring fires at rate_hz after the bodies have moved", "[sonar]") {
  const std::string robot = R"("sonar": {"rate_hz": 5})";
  World w(test::level_from_json(test::room_json(6, 6, 2, 3, 0, robot)), {1, false});
  for (int i = 0; i < 60; ++i) w.step();  // 1 s
  const auto& s = w.sonars.get(w.robot());
  // Fired on the first step, then every 0.2 s: at 1/60, 0.2, 0.4, 0.6, 0.8 and 1.0 s.
  CHECK(s.pending.size() == 6 * 16);
  CHECK(s.latest.size() == 16);
  CHECK(s.latest.front().time_s == Approx(1.0).margin(1e-9));
  CHECK(s.pending.front().time_s == Approx(1.0 / 60).margin(1e-9));
}

TEST_CASE("sonar: each cone's rays, cast against the flat segment index, read what b2World::RayCast reads", "[sonar]") {
  // The coffee run (walls, doors, furniture, people, carts), the robot put at 400 poses
  // over the floor: every transducer reads the nearest echo of its rays as casting each ray
  // through Box2D's broad phase gives it, to within Box2D's float precision. Twice: the
  // level's robot (5 m sonar: each cone looks up its own cells) and a small one with a short
  // range (each ring gathers its shapes once for all its cones).
  const bool small = GENERATE(false, true);
  Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  L.robot.sonar.noise_m = L.robot.sonar.noise_rel = 0;
  if (small) L.robot.radius_m = 0.05, L.robot.sonar.range_m = 0.2, L.robot.sonar.min_range_m = 0;
  World w(L, {1, false});
  for (int i = 0; i < 120; ++i) w.step();  // (people and carts under way)
  // (People touching nothing are out of Box2D's solver and broad phase, which b2World::RayCast
  // looks in; the sonar's scene has them all the same.)
  for (const BodyComp& b : w.bodies)
    if (b.kind == BodyKind::person) b.body->SetEnabled(true);
  auto& sonar = w.sonars.get(w.robot());
  b2Body* body = w.bodies.get(w.robot()).body;
  const SonarDef& def = sonar.def;
  const int n = sonar.rays_per_cone;
  std::mt19937 poses(7);
  const auto unit = [&] { return static_cast<double>(poses()) / static_cast<double>(std::mt19937::max()); };
  int echoes = 0;
  double worst = 0;
  for (int k = 0; k < 400; ++k) {
    body->SetTransform(b2Vec2(static_cast<float>(30 * unit()), static_cast<float>(16 * unit())),
                       static_cast<float>(6.283 * unit()));
    const auto got = fire_sonar_ring(w, sonar, body, L.robot.radius_m);
    const double x = body->GetPosition().x, y = body->GetPosition().y, th = body->GetAngle();
    for (std::size_t t = 0; t < def.transducers.size(); ++t) {
      const auto& tr = def.transducers[t];
      const Vec2 origin =
          Vec2(x, y) + rotate(L.robot.radius_m * Vec2(std::cos(tr.mount_rad), std::sin(tr.mount_rad)), th);
      double nearest = INFINITY;
      for (int r = 0; r < n; ++r) {
        const double angle = th + tr.beam_rad + def.cone_rad * (static_cast<double>(r) / (n - 1) - 0.5);
        const RayEcho e = cast_sonar_ray(w.physics(), origin, angle, def.range_m, def.specular_rad, body);
        if (e.echo) nearest = std::min(nearest, e.range_m);
      }
      const double want =
          std::isfinite(nearest) ? std::clamp(nearest, def.min_range_m, std::nextafter(def.range_m, 0.0)) : def.range_m;
      CAPTURE(k, t, got[t].range_m, want);
      worst = std::max(worst, std::abs(got[t].range_m - want));
      echoes += got[t].has_echo();
    }
  }
  // (Box2D casts in float, here 30 m from the origin: its ranges are good to about 1e-5 m,
  // a thousandth of the sonar's noise.)
  CHECK(worst < 1e-4);
  CAPTURE(small);
  CHECK(echoes > (small ? 100 : 400 * 8));  // (most transducers see something indoors; at 0.2 m, a few)
}
