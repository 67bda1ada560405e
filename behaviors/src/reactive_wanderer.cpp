#include "edi/behaviors/reactive_wanderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace edi::behaviors {

ReactiveWanderer::ReactiveWanderer(const MindSetup& setup, ReactiveWandererDef def)
    : def_(def), body_(setup.body), odometry_(setup.belief.pose) {
  view_.has_estimate = setup.belief.kind != Belief::Kind::ignorance;
  view_.estimate = odometry_.pose();
  view_.activations = {{"cruise", 0.0}, {"avoid", 0.0}};
}

Command ReactiveWanderer::step(const Perception& perception) {
  odometry_.apply(perception.odometry);
  view_.estimate = odometry_.pose();

  // Clearance from the body's edge, per side of the ring.
  constexpr double inf = std::numeric_limits<double>::infinity();
  double front = inf, left = inf, right = inf;
  for (const auto& r : perception.sonar) {
    if (!r.has_echo()) continue;
    const double mount_r = std::hypot(r.mount_x_m, r.mount_y_m);
    const double clearance = r.range_m + mount_r - body_.radius_m;
    const double a = wrap_angle(r.angle_rad);
    if (std::abs(a) <= def_.front_half_angle_rad) front = std::min(front, clearance);
    if (a > 0 && a < 2.0) left = std::min(left, clearance);
    if (a < 0 && a > -2.0) right = std::min(right, clearance);
  }

  // danger: 0 when the front is clear beyond slow_range, 1 at stop_range.
  const double danger = std::clamp((def_.slow_range_m - front) / (def_.slow_range_m - def_.stop_range_m), 0.0, 1.0);
  if (danger <= 0.0) {
    turn_sign_ = 0;
  } else if (turn_sign_ == 0) {
    turn_sign_ = left >= right ? 1 : -1;
  }

  Command cmd;
  cmd.speed_mps = body_.max_speed_mps * def_.cruise_fraction * (1.0 - danger);
  // Keep off side walls gently even when the front is clear.
  const double side_push = std::clamp((0.6 - std::min(left, right)) / 0.6, 0.0, 1.0);
  const double side_sign = left < right ? -1.0 : 1.0;
  cmd.turn_rps = body_.max_turn_rps * (danger * turn_sign_ + 0.4 * side_push * side_sign * (1.0 - danger));
  cmd.turn_rps = std::clamp(cmd.turn_rps, -body_.max_turn_rps, body_.max_turn_rps);

  view_.activations[0].degree = 1.0 - danger;
  view_.activations[1].degree = danger;
  return cmd;
}

}  // namespace edi::behaviors
