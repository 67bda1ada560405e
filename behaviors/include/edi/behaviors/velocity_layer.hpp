#pragma once
// The velocity layer under the blended command (reference: the speed cap). Speed never
// exceeds half the clearance in a lane ahead as wide as the robot, nor what the body
// allows; both speed and turn follow their targets with bounded acceleration and jerk,
// gentler with the coffee on board (the cup's slosh has a 0.3 s period). Braking for what
// is ahead is immediate. Pinned by "mind: the velocity layer's ramp never leaps to a target
// that has jumped past it" (tests/behaviors/fuzzy_mind_test.cpp).

#include "edi/behaviors/sensing_memory.hpp"
#include "edi/core/mind_setup.hpp"
#include "edi/core/perception.hpp"

namespace edi::behaviors {

/// A set point that follows its target with bounded rate of change and bounded change of
/// that rate (acceleration and jerk, for a speed): the velocity layer's speed and turn.
struct SmoothRamp {
  double value = 0.0, rate = 0.0;
  double step(double target, double max_rate, double max_jerk, double dt);
};

struct VelocityLayerDef {
  double max_accel_mps2 = 0.5;
  double max_jerk_mps3 = 2.5;
  double carry_accel_mps2 = 0.35;  ///< the same, with a full cup on board
  double carry_jerk_mps3 = 1.0;
  double max_turn_accel_rps2 = 2.0;
  double max_turn_jerk_rps3 = 20.0;
};

class VelocityLayer {
public:
  /// `min_speed_mps`: the slowest (most backward) speed the speed universe reaches.
  VelocityLayer(const VelocityLayerDef& def, const BodySpec& body, double min_speed_mps)
      : def_(def), body_(body), min_speed_mps_(min_speed_mps) {}
  /// This cycle's command for the speed and turn asked for; `recent` holds the echoes
  /// ahead (robot frame); `carrying`: the coffee is on board.
  [[nodiscard]] Command command(double speed, double turn, const SensingMemory& recent, bool carrying);

private:
  VelocityLayerDef def_;
  BodySpec body_;
  double min_speed_mps_;
  SmoothRamp speed_, turn_;
};

}  // namespace edi::behaviors
