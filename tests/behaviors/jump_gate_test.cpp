// The mind follows H's drift, not its jumps (behaviors/include/edi/behaviors/jump_gate.hpp).
#include "edi/behaviors/jump_gate.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace edi;
using namespace edi::behaviors;

TEST_CASE("mind: a settled robot does not follow H's jump to the far end of the corridor, turned round", "[mind]") {
  // Settled at (6.7, 21) heading north, H 0.3 m wide, from a known start. H's core then
  // moves 4 m down the corridor and turns round (a door percept matched to the corridor's
  // other end): held, for 15 s; H that stays there so long is made again round dead
  // reckoning (it settled on a look-alike). Drift within what dead reckoning can do is
  // followed all along.
  constexpr double kNorth = std::numbers::pi / 2;
  JumpGate gate;
  gate.start(0.3, deg_to_rad(5));
  const Vec2 at{6.7, 21.0};
  CHECK(gate.judge(at, kNorth, at + Vec2(0.3, 0.2), kNorth + 0.1, deg_to_rad(5), 0.3) == JumpGate::Verdict::follow);
  SECTION("turned round, or metres off: held, then H made again round dead reckoning") {
    const bool turned = GENERATE(true, false);
    const Vec2 core = turned ? Vec2(6.7, 20.5) : Vec2(6.7, 17.0);
    const double theta = turned ? -kNorth : kNorth;
    for (int k = 1; k < JumpGate::kAccepted; ++k)
      REQUIRE(gate.judge(at, kNorth, core, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::hold);
    CHECK(gate.judge(at, kNorth, core, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::remake);
    // As wide as dead reckoning may have drifted: H's width then and half a metre, 25 deg.
    CHECK(gate.last_bound_m() == Approx(0.8));
    CHECK(gate.last_bound_rad() == Approx(deg_to_rad(25)));
    // And from there on H, made round dead reckoning, agrees again.
    CHECK(gate.judge(at, kNorth, at, kNorth, deg_to_rad(25), 0.8) == JumpGate::Verdict::follow);
    SECTION("the robot was carried: H finds the same place again, and is believed") {
      // The walls fit nowhere round dead reckoning; H, from ignorance again, settles where
      // it had jumped to before. Held as long, then believed rather than made again.
      for (int k = 1; k < JumpGate::kAccepted; ++k)
        REQUIRE(gate.judge(at, kNorth, core, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::hold);
      CHECK(gate.judge(at, kNorth, core, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::reset);
    }
    SECTION("a jump elsewhere after H was made again is another look-alike: made again") {
      const Vec2 elsewhere = core + Vec2(5.0, 0.0);
      for (int k = 1; k < JumpGate::kAccepted; ++k)
        REQUIRE(gate.judge(at, kNorth, elsewhere, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::hold);
      CHECK(gate.judge(at, kNorth, elsewhere, theta, deg_to_rad(5), 0.3) == JumpGate::Verdict::remake);
    }
  }
  SECTION("a robot that has run far since H last agreed may have drifted further") {
    gate.ran(30.0);  // 0.5 + 0.3 + 3 m and 20 + 5 + 60 deg
    CHECK(gate.judge(at, kNorth, at + Vec2(0, 3.5), kNorth + deg_to_rad(60), deg_to_rad(5), 0.3) ==
          JumpGate::Verdict::follow);
  }
  SECTION("from ignorance, the first H is followed wherever it is") {
    JumpGate fresh;
    fresh.start(JumpGate::kUnbounded, JumpGate::kUnbounded);
    CHECK(fresh.judge(at, kNorth, Vec2(1, 1), -kNorth, deg_to_rad(5), 0.3) == JumpGate::Verdict::follow);
    // ... and from then on, its jumps are not; but the pose is only H's own pick, so an H
    // that stays jumped is believed, at once.
    for (int k = 1; k < JumpGate::kAccepted; ++k)
      REQUIRE(fresh.judge(at, kNorth, Vec2(10, 10), kNorth, deg_to_rad(5), 0.3) == JumpGate::Verdict::hold);
    CHECK(fresh.judge(at, kNorth, Vec2(10, 10), kNorth, deg_to_rad(5), 0.3) == JumpGate::Verdict::reset);
  }
}
