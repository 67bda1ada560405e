// The velocity layer and the wheels. The command (speed, turn rate) is ramped under
// acceleration limits into two wheel surface speeds. Each wheel then pushes its contact
// point toward that speed with a force bounded by the floor's friction under it, and the
// same bound resists sideways sliding, so on a wet floor the body does not follow the
// wheels: it slips, and odometry, which counts wheel turns, drifts.
#include "edi/engine/world.hpp"

#include <algorithm>
#include <cmath>

namespace edi::engine {
namespace {

constexpr double kSlipScale_mps = 0.05;    // contact slip at which grip reaches 76 % (tanh 1)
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
    d.speed_mps = approach(d.speed_mps, std::isfinite(v_cmd) ? v_cmd : 0.0, d.max_accel_mps2 * kPhysicsDt);
    d.turn_rps = approach(d.turn_rps, std::isfinite(w_cmd) ? w_cmd : 0.0, d.max_turn_accel_rps2 * kPhysicsDt);
    d.wheel_left_mps = d.speed_mps - d.turn_rps * d.half_track_m;
    d.wheel_right_mps = d.speed_mps + d.turn_rps * d.half_track_m;

    const double mass = body->GetMass(), inertia = body->GetInertia();
    const double normal_N = mass * kGravity / 2.0;  // two drive wheels carry the robot
    const double heading = body->GetAngle();
    const Vec2 forward{std::cos(heading), std::sin(heading)};
    const Vec2 left{-forward.y(), forward.x()};
    const Vec2 center{body->GetWorldCenter().x, body->GetWorldCenter().y};
    const Vec2 v{body->GetLinearVelocity().x, body->GetLinearVelocity().y};
    const double omega = body->GetAngularVelocity();

    for (int side : {+1, -1}) {
      const Vec2 arm = side * d.half_track_m * left;  // left wheel is +1
      const Vec2 contact = center + arm;
      const Vec2 v_contact = v + omega * Vec2(-arm.y(), arm.x());
      const double wheel = side > 0 ? d.wheel_left_mps : d.wheel_right_mps;
      const Vec2 slip = wheel * forward - v_contact;  // what the wheel wants minus what the floor does
      const double slip_mps = slip.norm();
      if (slip_mps < 1e-12) continue;
      const Vec2 u = slip / slip_mps;
      // The force that would cancel the slip in one step (an impulse, shared by the two
      // wheels, so halved), bounded by the friction the floor can give at this slip.
      const double cross = arm.x() * u.y() - arm.y() * u.x();
      const double eff_mass = 1.0 / (1.0 / mass + cross * cross / inertia);
      const double cancel_N = 0.5 * eff_mass * slip_mps / kPhysicsDt;
      const double mu = w.friction_at(contact);
      const double grip_N = mu * normal_N * std::tanh(slip_mps / kSlipScale_mps);
      const Vec2 f = std::min(cancel_N, grip_N) * u;
      body->ApplyForce({static_cast<float>(f.x()), static_cast<float>(f.y())},
                       {static_cast<float>(contact.x()), static_cast<float>(contact.y())}, true);
    }
    // Rolling resistance opposes motion along the heading.
    const double v_fwd = v.dot(forward);
    if (std::abs(v_fwd) > 1e-6) {
      const double drag = std::min(kRollingResistance * mass * kGravity, mass * std::abs(v_fwd) / kPhysicsDt);
      const Vec2 f = -std::copysign(drag, v_fwd) * forward;
      body->ApplyForceToCenter({static_cast<float>(f.x()), static_cast<float>(f.y())}, true);
    }
  }
}

}  // namespace edi::engine
