// The occupancy grid: hits at the echo's range on the beam's axis, misses short of it.
#include "edi/behaviors/sensing_memory.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::behaviors;

namespace {
SonarReading beam(double angle_rad, double range_m) {
  SonarReading r;
  r.angle_rad = angle_rad, r.range_m = range_m, r.max_range_m = 5;
  return r;
}
}  // namespace

TEST_CASE("occupancy grid: nothing in the cone was nearer than the echo, off its axis too", "[grid]") {
  // A cone that grazed a person 2.5 m ahead put its echo on its axis, 0.44 m to the side
  // of him: a smeared cell. A later beam, its axis 9 deg off that cell (inside its 25 deg
  // cone), echoes off a wall 4 m away: nothing was within that cone nearer than 4 m. Taking
  // its misses along its axis only, the smeared cell stood, and FOLLOW saw the walker 0.4 m
  // wider than he is, on the side where the wider lane was (coffee_run).
  const Pose2 at{0, 0, 0};
  const double cone = 0.436;
  const Vec2 smear{2.5, 0.0};
  auto run = [&](double cone_rad) {
    OccupancyGrid g(OccupancyGrid::Def{.cone_rad = cone_rad});
    for (int k = 0; k < 3; ++k) g.update(at, {beam(0.0, 2.5)});
    const double before = g.at(smear);
    for (int k = 0; k < 6; ++k) g.update(at, {beam(0.35 * cone, 4.0)});
    return std::pair{before, g.at(smear)};
  };
  const auto [axis_before, axis_after] = run(0.0);
  const auto [cone_before, cone_after] = run(cone);
  CHECK(axis_before > 0.5);
  CHECK(cone_before > 0.5);
  CHECK(axis_after > 0.5);   // along the axis only: it stands
  CHECK(cone_after < 0.5);   // through the cone: cleared
  // The wall the later beam hit is a hit either way.
  OccupancyGrid g(OccupancyGrid::Def{.cone_rad = cone});
  for (int k = 0; k < 3; ++k) g.update(at, {beam(0.35 * cone, 4.0)});
  CHECK(g.at(Vec2(4.0 * std::cos(0.35 * cone), 4.0 * std::sin(0.35 * cone))) > 0.5);
}
