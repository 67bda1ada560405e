// The reactive baseline: slow and turn away from what is ahead, cruise when clear.
#include "edi/behaviors/reactive_wanderer.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::behaviors;

namespace {
Perception ring(double front_left_m, double front_right_m) {
  Perception p;
  for (double deg : {10.0, 30.0, -10.0, -30.0, 90.0, -90.0}) {
    SonarReading r;
    r.angle_rad = deg_to_rad(deg);
    r.mount_x_m = 0.25 * std::cos(r.angle_rad);
    r.mount_y_m = 0.25 * std::sin(r.angle_rad);
    r.max_range_m = 5.0;
    r.range_m = std::abs(deg) > 60 ? 5.0 : (deg > 0 ? front_left_m : front_right_m);
    p.sonar.push_back(r);
  }
  return p;
}
}  // namespace

TEST_CASE("wanderer: cruises when the way is clear", "[wanderer]") {
  ReactiveWanderer m(MindSetup{});
  const Command c = m.step(ring(5, 5));
  CHECK(c.speed_mps > 0.3);
  CHECK(std::abs(c.turn_rps) < 1e-9);
}

TEST_CASE("wanderer: turns away from the nearer side and slows", "[wanderer]") {
  ReactiveWanderer m(MindSetup{});
  const Command c = m.step(ring(1.2, 0.7));  // closer on the right
  CHECK(c.turn_rps > 0.2);                   // turns left
  CHECK(c.speed_mps < 0.3);
}

TEST_CASE("wanderer: stops when the front is blocked", "[wanderer]") {
  ReactiveWanderer m(MindSetup{});
  const Command c = m.step(ring(0.1, 0.1));
  CHECK(c.speed_mps == Approx(0.0).margin(1e-9));
  CHECK(std::abs(c.turn_rps) > 1.0);
}

TEST_CASE("wanderer: dead-reckons its estimate from odometry", "[wanderer]") {
  MindSetup s;
  s.belief.pose = {1, 2, 0};
  ReactiveWanderer m(s);
  Perception p = ring(5, 5);
  p.odometry = {0.5, 0.0, std::numbers::pi / 2};
  m.step(p);
  p.odometry = {1.0, 0.0, 0.0};
  m.step(p);
  CHECK(m.view().estimate.x_m == Approx(1.5));
  CHECK(m.view().estimate.y_m == Approx(3.0));
}
