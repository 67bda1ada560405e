// The velocity layer: the speed cap by the clearance ahead, and ramps of bounded rate and jerk.
#include "edi/behaviors/velocity_layer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace edi;
using namespace edi::behaviors;

TEST_CASE("velocity layer: the ramp's ramp never leaps to a target that has jumped past it", "[mind][velocity]") {
  // Braking toward a low speed (a rate still falling) when the target jumps back up: the
  // ramp turns back at its bounded jerk, it does not snap up to the new target. Over a run
  // of random targets, no step changes the set point by more than the rate bound allows.
  SmoothRamp r{0.0633, -0.2};
  const double before = r.value;
  r.step(0.15, 0.35, 1.0, 0.1);
  CHECK(r.value < before);  // still falling, a little less fast
  CHECK(r.value > before - 0.035);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> target(-0.2, 0.6);
  SmoothRamp q;
  double worst = 0, t = 0.2;
  for (int k = 0; k < 5000; ++k) {
    if (k % 7 == 0) t = target(rng);
    const double v = q.value;
    q.step(t, 0.35, 1.0, 0.1);
    worst = std::max(worst, std::abs(q.value - v));
  }
  CHECK(worst <= 0.035 + 1e-12);
}

TEST_CASE("velocity layer: never faster than half the clearance ahead, and gentler with the coffee on board",
          "[mind][velocity]") {
  BodySpec body;  // radius 0.25 m, 0.6 m/s
  SensingMemory recent(150);
  Perception p;
  // An echo straight ahead, 0.7 m from the centre: 0.45 m from the body's edge.
  p.sonar.push_back({0.2, 0.0, 0.0, 0.5, 5.0, 0.0});
  recent.update(p);
  VelocityLayer free(VelocityLayerDef{}, body, -0.2), carrying(VelocityLayerDef{}, body, -0.2);
  const double cap = (0.45 - 0.05) / 2;
  double fastest = 0, last = 0, biggest_step = 0;
  for (int k = 0; k < 60; ++k) {
    fastest = std::max(fastest, free.command(0.6, 0.0, recent, false).speed_mps);
    const double v = carrying.command(0.6, 0.0, recent, true).speed_mps;
    biggest_step = std::max(biggest_step, std::abs(v - last));
    last = v;
  }
  CHECK(fastest == Approx(cap));  // up to the cap, and no further
  CHECK(last == Approx(cap));
  CHECK(biggest_step <= VelocityLayerDef{}.carry_accel_mps2 * 0.1 + 1e-12);
  // The turn, within what the body can.
  VelocityLayer turning(VelocityLayerDef{}, body, -0.2);
  double turn = 0;
  for (int k = 0; k < 60; ++k) turn = turning.command(0.0, 5.0, recent, false).turn_rps;
  CHECK(turn == Approx(body.max_turn_rps));
}
