// The velocity layer and the wheels. The command (speed, turn rate) is ramped under
// acceleration limits into two wheel surface speeds. Each wheel then pushes its contact
// point toward that speed with a force bounded by the floor's friction under it, and the
// same bound resists sideways sliding, so on a wet floor the body does not follow the
// wheels: it slips, and odometry, which counts wheel turns, drifts.
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace edi::engine {
namespace {

constexpr double kSlipScale_mps = 0.05;  // contact slip at which grip reaches 76 % (tanh 1)
constexpr double kRollingResistance = 0.015;

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

void drive_system(World& w) {
  for (std::size_t i = 0; i < w.drives.size(); ++i) {
    DriveComp& d = w.drives.at(i);
    b2Body* body = w.bodies.get(w.drives.owner(i)).body;

    const double v_cmd = std::clamp(d.command.speed_mps, -d.max_speed_mps, d.max_speed_mps);
    const double w_cmd = std::clamp(d.command.turn_rps, -d.max_turn_rps, d.max_turn_rps);
    d.speed_mps = approach(d.speed_mps, std::isfinite(v_cmd) ? v_cmd : 0.0, d.max_accel_mps2 * kPhysicsDt_s);
    d.turn_rps = approach(d.turn_rps, std::isfinite(w_cmd) ? w_cmd : 0.0, d.max_turn_accel_rps2 * kPhysicsDt_s);
    d.wheel_left_mps = d.speed_mps - d.turn_rps * d.half_track_m;
    d.wheel_right_mps = d.speed_mps + d.turn_rps * d.half_track_m;

    const double mass = body->GetMass(), inertia = body->GetInertia();
    const double normal_N = mass * kGravity_mps2 / 2.0;  // two drive wheels carry the robot
    const double heading = body->GetAngle();
    const Vec2 forward{std::cos(heading), std::sin(heading)};
    const Vec2 left{-forward.y(), forward.x()};
    const Vec2 center{body->GetWorldCenter().x, body->GetWorldCenter().y};
    const Vec2 v{body->GetLinearVelocity().x, body->GetLinearVelocity().y};
    const double omega = body->GetAngularVelocity();

    // Rolling resistance opposes motion along the heading; the wheels must make up for it.
    const double v_fwd = v.dot(forward);
    Vec2 rolling_N{0, 0};
    if (std::abs(v_fwd) > 1e-6)
      rolling_N =
          -std::copysign(std::min(kRollingResistance * mass * kGravity_mps2, mass * std::abs(v_fwd) / kPhysicsDt_s),
                         v_fwd) *
          forward;
    body->ApplyForceToCenter({static_cast<float>(rolling_N.x()), static_cast<float>(rolling_N.y())}, true);
    const Vec2 rolling_dv = rolling_N * (kPhysicsDt_s / mass);

    // The two contacts, left then right, and what each wheel wants of the floor.
    const Vec2 arm[2] = {d.half_track_m * left, -d.half_track_m * left};
    const double wheel[2] = {d.wheel_left_mps, d.wheel_right_mps};
    Vec2 slip[2];
    for (int k = 0; k < 2; ++k) slip[k] = wheel[k] * forward - (v + omega * Vec2(-arm[k].y(), arm[k].x()));

    // The contact forces that would cancel both slips in one step, solved together since
    // each wheel's force moves the other's contact too. A rigid body has three degrees of
    // freedom and the two contacts four constraints (their velocities along the axle are
    // always equal), so the system is rank 3: take its minimum-norm solution.
    Eigen::Matrix4d A;
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 2; ++col) {
        // d(v_contact[row]) / d(F[col]) * dt: linear part plus the rotation it causes.
        const Vec2 r = arm[row], a = arm[col];
        Eigen::Matrix2d block = Eigen::Matrix2d::Identity() / mass;
        // omega gain from F: (a x F) / I; contact velocity from omega: omega * perp(r).
        block(0, 0) += (-r.y()) * (-a.y()) / inertia;
        block(0, 1) += (-r.y()) * (a.x()) / inertia;
        block(1, 0) += (r.x()) * (-a.y()) / inertia;
        block(1, 1) += (r.x()) * (a.x()) / inertia;
        A.block<2, 2>(2 * row, 2 * col) = block * kPhysicsDt_s;
      }
    const Eigen::Vector4d b(slip[0].x() - rolling_dv.x(), slip[0].y() - rolling_dv.y(), slip[1].x() - rolling_dv.x(),
                            slip[1].y() - rolling_dv.y());
    const Eigen::Vector4d cancel = A.completeOrthogonalDecomposition().solve(b);

    for (int k = 0; k < 2; ++k) {
      Vec2 f(cancel(2 * k), cancel(2 * k + 1));
      // Bounded by the grip the floor gives at this slip: a smooth friction curve.
      const Vec2 contact = center + arm[k];
      const double grip_N = w.friction_at(contact) * normal_N * std::tanh(slip[k].norm() / kSlipScale_mps);
      if (f.norm() > grip_N) f *= grip_N / f.norm();
      body->ApplyForce({static_cast<float>(f.x()), static_cast<float>(f.y())},
                       {static_cast<float>(contact.x()), static_cast<float>(contact.y())}, true);
    }
  }
}

}  // namespace edi::engine
