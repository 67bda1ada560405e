// The stall escape: when it sees a stall, and how it drives the robot out.
#include "edi/behaviors/stall_escape.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace edi;
using namespace edi::behaviors;

TEST_CASE(
    "stall escape: five seconds on the spot is a stall and turning round is not, then turn to the way and go along",
    "[mind][escape]") {
  StallEscape e;
  for (int k = 0; k < 49; ++k) CHECK_FALSE(e.stalled({1.0 + 0.001 * (k % 3), 1.0}));
  CHECK(e.stalled({1.0, 1.0}));  // the 50th cycle within 12 cm
  // Turning on the spot, a whole radian over the five seconds, is going somewhere.
  StallEscape spinning;
  for (int k = 0; k < 50; ++k) {
    spinning.turned(0.02);
    CHECK_FALSE(spinning.stalled({1.0, 1.0}));
  }
  // Wandering off 20 cm is no stall either.
  StallEscape wandering;
  for (int k = 0; k < 50; ++k) CHECK_FALSE(wandering.stalled({1.0 + 0.004 * k, 1.0}));
  // The escape: the way's corner due east, the robot facing north. It turns on the spot ...
  e.start({2.0, 1.0}, {1.0, 1.0}, 10.0);
  REQUIRE(e.active());
  auto d = e.drive({1.0, 1.0, std::numbers::pi / 2}, 10.1, 1.7);
  REQUIRE(d);
  CHECK(d->first == 0.0);
  CHECK(d->second == Approx(-1.7));
  // ... facing the way, goes along it ...
  d = e.drive({1.0, 1.0, 0.05}, 11.0, 1.7);
  REQUIRE(d);
  CHECK(d->first > 0.0);
  // ... and 0.6 m on hands back to the plan.
  CHECK_FALSE(e.drive({1.65, 1.0, 0.0}, 14.0, 1.7));
  CHECK_FALSE(e.active());
  // An escape that never faces its way ends after 8 s all the same.
  e.start({2.0, 1.0}, {1.0, 1.0}, 20.0);
  CHECK(e.drive({1.0, 1.0, std::numbers::pi}, 27.9, 0.1));
  CHECK_FALSE(e.drive({1.0, 1.0, std::numbers::pi}, 28.1, 0.1));
}
