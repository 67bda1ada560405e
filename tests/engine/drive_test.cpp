// Wheels, slip and odometry: the same commands on a dry and on a wet floor.
#include "edi/engine/drive.hpp"
#include "support/test_world.hpp"

#include <box2d/box2d.h>
#include <Eigen/QR>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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

TEST_CASE("drive: the wheel forces are the least-squares, least-norm solution of the contacts' equations", "[drive]") {
  // The reference: the 4 x 4 system of both contacts' velocity changes under both forces
  // (linear part plus the turn each force causes), solved by a complete orthogonal
  // decomposition, which gives the least-squares solution of least norm of any system.
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1.0 / 60;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const double heading = 3.2 * u(gen), mass = 12 + 10 * u(gen), inertia = mass * (0.1 + 0.05 * u(gen));
    const double h = 0.15 + 0.1 * u(gen);
    const Vec2 forward{std::cos(heading), std::sin(heading)}, left{-forward.y(), forward.x()};
    // Wants that a rigid body cannot meet exactly (different along the axle) as well.
    const Vec2 want_l{u(gen), u(gen)}, want_r{u(gen), u(gen)};
    const Vec2 arm[2] = {h * left, -h * left};
    Eigen::Matrix4d A;
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 2; ++col) {
        const Vec2 r = arm[row], a = arm[col];
        Eigen::Matrix2d block = Eigen::Matrix2d::Identity() / mass;
        block(0, 0) += r.y() * a.y() / inertia;
        block(0, 1) -= r.y() * a.x() / inertia;
        block(1, 0) -= r.x() * a.y() / inertia;
        block(1, 1) += r.x() * a.x() / inertia;
        A.block<2, 2>(2 * row, 2 * col) = block * dt;
      }
    const Eigen::Vector4d b(want_l.x(), want_l.y(), want_r.x(), want_r.y());
    const Eigen::Vector4d ref = A.completeOrthogonalDecomposition().solve(b);
    const ContactForces got = contact_forces({mass, inertia, forward, h}, want_l, want_r, dt);
    const Eigen::Vector4d ours(got.left.x(), got.left.y(), got.right.x(), got.right.y());
    worst = std::max(worst, (ours - ref).norm() / std::max(1.0, ref.norm()));
  }
  CHECK(worst < 1e-9);
}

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

TEST_CASE("drive: a robot at rest with nothing to do sleeps, and wakes to a command", "[drive]") {
  // A sleeping body is one Box2D skips each step; the wheels' forces of zero must not keep
  // waking it, and a command must.
  World w(test::level_from_json(test::room_json(20, 20, 4, 10, 0, kExactEncoders)), {1, false});
  const b2Body* body = w.bodies.get(w.robot()).body;
  test::drive_for(w, 2, 0.0, 0.0);
  CHECK_FALSE(body->IsAwake());
  test::drive_for(w, 2, 0.4, 0.0);
  CHECK(body->IsAwake());
  CHECK(w.robot_pose().x_m > 4.5);
}
