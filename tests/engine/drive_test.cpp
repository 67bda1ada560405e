// Wheels, slip and odometry: the same commands on a dry and on a wet floor.
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace edi;
using namespace edi::engine;

namespace {

const char* kExactEncoders = R"("odometry": {"noise_rel": 0, "heading_noise_deg_per_m": 0})";

struct PoseError {
  double position_m, heading_rad;
};

// A drive with accelerations, turns and stops, then a straight leg on which any heading
// error shows as position error.
PoseError slip_error(bool wet) {
  const std::string zone = wet ? R"("zones": [{"kind": "wet", "rect": [0, 0, 20, 20]}])" : "";
  World w(test::level_from_json(test::room_json(20, 20, 4, 10, 0, kExactEncoders, zone)), {1, false});
  // Cruise, swing round a corner at speed, turn in place, stop: an ordinary manoeuvre.
  test::drive_for(w, 4, 0.6, 0.0);
  test::drive_for(w, 2, 0.6, 1.5);
  test::drive_for(w, 3, 0.5, -1.2);
  test::drive_for(w, 2, 0.0, 1.7);
  test::drive_for(w, 6, 0.6, 0.0);
  test::drive_for(w, 2, 0.0, 0.0);
  const Pose2 odo = w.odometries.get(w.robot()).pose, truth = w.robot_pose();
  return {(odo.position() - truth.position()).norm(), std::abs(wrap_angle(odo.theta_rad - truth.theta_rad))};
}

}  // namespace

TEST_CASE("drive: on a dry floor the robot moves as commanded", "[drive]") {
  World w(test::level_from_json(test::room_json(20, 20, 4, 10, 0, kExactEncoders)), {1, false});
  test::drive_for(w, 3, 0.5, 0.0);
  CHECK(w.robot_velocity().x() == Approx(0.5).margin(0.01));
  CHECK(std::abs(w.robot_velocity().y()) < 0.01);
  test::drive_for(w, 2, 0.0, 1.0);
  CHECK(w.robot_turn_rate() == Approx(1.0).margin(0.03));
}

TEST_CASE("drive: speed and turn rate ramp under acceleration limits", "[drive]") {
  World w(test::level_from_json(test::room_json(20, 20, 4, 10, 0, kExactEncoders)), {1, false});
  test::drive_for(w, 0.25, 0.6, 0.0);
  const auto& d = w.drives.get(w.robot());
  CHECK(d.speed_mps == Approx(0.25 * d.max_accel_mps2).margin(0.02));
  CHECK(w.robot_velocity().norm() < 0.3);
}

TEST_CASE("drive: the same commands slip far more on a wet floor", "[drive][slip]") {
  const PoseError dry = slip_error(false), wet = slip_error(true);
  INFO("odometry error dry " << dry.position_m << " m " << dry.heading_rad << " rad, wet " << wet.position_m << " m "
                             << wet.heading_rad << " rad");
  CHECK(dry.position_m < 0.03);
  CHECK(dry.heading_rad < 0.003);
  CHECK(wet.position_m > 0.05);
  CHECK(wet.heading_rad > 0.01);
  CHECK(wet.position_m > 4 * dry.position_m);
}

TEST_CASE("drive: odometry counts wheel turns, so a blocked robot's odometry runs on", "[drive][odometry]") {
  // Pushing into a wall: the wheels turn (and slip), the body stays.
  World w(test::level_from_json(test::room_json(6, 6, 5.4, 3, 0, kExactEncoders)), {1, false});
  test::drive_for(w, 4, 0.3, 0.0);
  const double truth = w.robot_pose().x_m;
  const double odo = w.odometries.get(w.robot()).pose.x_m;
  CHECK(truth < 5.7);
  CHECK(odo - truth > 0.5);
  CHECK(w.scoring().collisions == 1);
}

TEST_CASE("odometry: drift accumulates with the noise and the distance", "[odometry]") {
  const std::string noisy = R"("odometry": {"noise_rel": 0.02, "heading_noise_deg_per_m": 2})";
  auto error_after = [&](const std::string& odo, double seconds, std::uint64_t seed) {
    World w(test::level_from_json(test::room_json(40, 10, 3, 5, 0, odo)), {seed, false});
    test::drive_for(w, seconds, 0.5, 0.0);
    return (w.odometries.get(w.robot()).pose.position() - w.robot_pose().position()).norm();
  };
  double exact = 0, short_run = 0, long_run = 0;
  const int seeds = 12;
  for (std::uint64_t s = 1; s <= seeds; ++s) {
    exact += error_after(kExactEncoders, 60, s) / seeds;
    short_run += error_after(noisy, 15, s) / seeds;
    long_run += error_after(noisy, 60, s) / seeds;
  }
  INFO("mean error: exact " << exact << ", noisy 7 m " << short_run << ", noisy 30 m " << long_run);
  CHECK(exact < 0.1);  // rolling resistance needs a little slip even on a dry floor
  CHECK(long_run > 5 * exact);
  CHECK(long_run > 2 * short_run);
}
