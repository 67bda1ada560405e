// The velocity layer and the wheels. The command (speed, turn rate) is ramped under
// acceleration limits into two wheel surface speeds. Each wheel then pushes its contact
// point toward that speed with a force bounded by the floor's friction under it, and the
// same bound resists sideways sliding, so on a wet floor the body does not follow the
// wheels: it slips, and odometry, which counts wheel turns, drifts.
#include "edi/engine/drive.hpp"
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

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

// In the body's frame the system splits in two. Along the heading, forces p_l and p_r change
// both contacts' speed by dt (p_l + p_r) / m and, turning the body, the left one by
// -dt h^2 (p_r - p_l) / I and the right one by as much the other way: two equations for two
// unknowns. Along the axle both contacts change by dt (q_l + q_r) / m, one velocity for two
// wants: their mean, shared equally (the least norm). An orthogonal change of frame keeps
// both least squares and least norm.
ContactForces contact_forces(const DriveBody& b, const Vec2& want_left, const Vec2& want_right, double dt_s) {
  const Vec2 left{-b.forward.y(), b.forward.x()};
  const double fl = want_left.dot(b.forward), fr = want_right.dot(b.forward);
  const double sum_p = b.mass_kg * (fl + fr) / (2.0 * dt_s);
  const double diff_p = b.inertia_kgm2 * (fr - fl) / (2.0 * b.half_track_m * b.half_track_m * dt_s);
  const double q = b.mass_kg * (want_left.dot(left) + want_right.dot(left)) / (4.0 * dt_s);
  return {0.5 * (sum_p - diff_p) * b.forward + q * left, 0.5 * (sum_p + diff_p) * b.forward + q * left};
}

void drive_system(World& w) {
  for (std::size_t i = 0; i < w.drives.size(); ++i) {
    DriveComp& d = w.drives.at(i);
    b2Body* body = w.bodies.get(w.drives.owner(i)).body;

    const double v_cmd = std::clamp(d.command.speed_mps, -d.max_speed_mps, d.max_speed_mps);
    const double w_cmd = std::clamp(d.command.turn_rps, -d.max_turn_rps, d.max_turn_rps);
    // A robot asleep (Box2D's: at rest, untouched) with nothing asked of it and its wheels
    // still would get forces of zero, which wake nothing: it is left as it is.
    if (!body->IsAwake() && d.speed_mps == 0 && d.turn_rps == 0 && v_cmd == 0 && w_cmd == 0) continue;
    d.speed_mps = approach(d.speed_mps, std::isfinite(v_cmd) ? v_cmd : 0.0, d.max_accel_mps2 * kPhysicsDt_s);
    d.turn_rps = approach(d.turn_rps, std::isfinite(w_cmd) ? w_cmd : 0.0, d.max_turn_accel_rps2 * kPhysicsDt_s);
    d.wheel_left_mps = d.speed_mps - d.turn_rps * d.half_track_m;
    d.wheel_right_mps = d.speed_mps + d.turn_rps * d.half_track_m;

    const double mass = body->GetMass(), inertia = body->GetInertia();
    const double normal_N = mass * kGravity_mps2 / 2.0;  // two drive wheels carry the robot
    // (Box2D's own sine and cosine of the body's angle, which is a float itself.)
    const b2Rot& heading = body->GetTransform().q;
    const Vec2 forward{heading.c, heading.s};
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
    // A force of zero wakes nothing: a robot at rest with nothing asked of it may sleep (Box2D
    // then skips it until a command or a touch wakes it). Pinned by "drive: a robot at rest
    // with nothing to do sleeps, and wakes to a command".
    body->ApplyForceToCenter({static_cast<float>(rolling_N.x()), static_cast<float>(rolling_N.y())},
                             rolling_N.squaredNorm() > 0);
    const Vec2 rolling_dv = rolling_N * (kPhysicsDt_s / mass);

    // The two contacts, left then right, and what each wheel wants of the floor.
    const Vec2 arm[2] = {d.half_track_m * left, -d.half_track_m * left};
    const double wheel[2] = {d.wheel_left_mps, d.wheel_right_mps};
    Vec2 slip[2];
    for (int k = 0; k < 2; ++k) slip[k] = wheel[k] * forward - (v + omega * Vec2(-arm[k].y(), arm[k].x()));

    // The contact forces that would cancel both slips in one step, solved together since
    // each wheel's force moves the other's contact too.
    const ContactForces cancel = contact_forces({mass, inertia, forward, d.half_track_m}, slip[0] - rolling_dv,
                                                slip[1] - rolling_dv, kPhysicsDt_s);
    const Vec2 cancel_at[2] = {cancel.left, cancel.right};

    for (int k = 0; k < 2; ++k) {
      Vec2 f = cancel_at[k];
      // Bounded by the grip the floor gives at this slip: a smooth friction curve.
      const Vec2 contact = center + arm[k];
      const double grip_N = w.friction_at(contact) * normal_N * std::tanh(slip[k].norm() / kSlipScale_mps);
      if (f.norm() > grip_N) f *= grip_N / f.norm();
      body->ApplyForce({static_cast<float>(f.x()), static_cast<float>(f.y())},
                       {static_cast<float>(contact.x()), static_cast<float>(contact.y())}, f.squaredNorm() > 0);
    }
  }
}

}  // namespace edi::engine
