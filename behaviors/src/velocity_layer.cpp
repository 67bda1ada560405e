#include "edi/behaviors/velocity_layer.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {

double SmoothRamp::step(double target, double max_rate, double max_jerk, double dt) {
  // Aim to close the gap in ~0.4 s, within the rate bound, changing the rate smoothly.
  const double want = std::clamp((target - value) / 0.4, -max_rate, max_rate);
  rate += std::clamp(want - rate, -max_jerk * dt, max_jerk * dt);
  // Arrived when this step crosses the target: then at it, and at rest. (A rate still of
  // the other sign, the value turning back toward a target that has jumped past it, is
  // no arrival: snapped to the target, a speed still falling had leapt up to a new one in
  // a cycle, and a full cup spilt. Pinned by "mind: the velocity layer's ramp never leaps
  // to a target that has jumped past it".)
  const double before = value;
  value += rate * dt;
  if ((before <= target && value > target) || (before >= target && value < target)) {
    value = target;
    rate = 0;
  }
  return value;
}

Command VelocityLayer::command(double speed, double turn, const SensingMemory& recent, bool carrying) {
  // Never faster than half the clearance in a lane ahead as wide as the robot (reference:
  // the speed cap), nor than the body allows. Braking for the cap is immediate.
  double ahead = 0.8;
  for (const Vec2& q : recent.points())
    if (q.x() > 0 && std::abs(q.y()) < body_.radius_m + 0.05) ahead = std::min(ahead, q.x() - body_.radius_m);
  // Half the clearance beyond a 5 cm stand-off: it stops short of what is ahead.
  const double cap = std::max(0.0, ahead - 0.05) / 2;
  // No faster backwards than the speed universe reaches (terms.rules), forwards than the body.
  double target = std::clamp(speed, min_speed_mps_, body_.max_speed_mps);
  if (target > 0) target = std::min(target, cap);
  constexpr double dt = 0.1;
  Command cmd;
  // With the coffee on board, gentler: the drive takes each cycle's change of speed at its
  // own acceleration limit, in a pulse, and a change of sign every cycle or two (KEEP-OFF's
  // "slow" and FOLLOW's "medium" trading places beside a person) pumps the slosh, whose
  // period is 0.3 s. A low jerk keeps the speed's acceleration from swinging that fast.
  cmd.speed_mps = speed_.step(target, carrying ? def_.carry_accel_mps2 : def_.max_accel_mps2,
                              carrying ? def_.carry_jerk_mps3 : def_.max_jerk_mps3, dt);
  if (cmd.speed_mps > cap) {
    cmd.speed_mps = speed_.value = cap;
    speed_.rate = 0;
  }
  cmd.turn_rps = turn_.step(std::clamp(turn, -body_.max_turn_rps, body_.max_turn_rps), def_.max_turn_accel_rps2,
                            def_.max_turn_jerk_rps3, dt);
  return cmd;
}

}  // namespace edi::behaviors
