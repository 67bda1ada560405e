#pragma once
// The way out of a stall. Behaviors blended by context have local minima: facing a jamb in
// a doorway, or a wall's corner at a junction, the step in charge turns the robot toward
// its way, KEEP-OFF (in context as soon as the wall is ahead) turns it back, and the robot
// stands turning to and fro until the executive's patience runs out a minute later. A round
// robot can always turn on the spot. Stalled (hardly moved or turned for 5 s) short of its
// goal, the robot turns in place to the first corner of the shortest free way on the map to
// what the step in charge heads for, goes on a little along it, and hands back to the plan.
// The mind says when a plan leg is under way and where the way's corner is; this part keeps
// the track and drives the escape. Pinned by "mind: stalled facing a jamb, the robot turns
// on the spot to the free way and goes on" (tests/behaviors/fuzzy_mind_test.cpp) and
// "stall escape: ..." (tests/behaviors/stall_escape_test.cpp).

#include "edi/core/geometry.hpp"

#include <deque>
#include <optional>

namespace edi::behaviors {

class StallEscape {
public:
  /// The way's first corner is at least this far on (what the mind aims the escape at).
  static constexpr double kAimAtLeast_m = 0.4;

  /// Each cycle: the robot's turn since the last.
  void turned(double dtheta_rad) { turned_rad_ += dtheta_rad; }
  /// No leg under way, or at its goal: no stall to watch for, and none to escape.
  void idle();
  /// Notes where the robot is this cycle; true when it has stalled: 5 s within 12 cm, and
  /// turned less than 0.8 rad on the whole.
  [[nodiscard]] bool stalled(const Vec2& here);
  /// Sets off toward `aim` (the free way's first corner) from `here` at `t`.
  void start(const Vec2& aim, const Vec2& here, double t);
  [[nodiscard]] bool active() const { return escape_.has_value(); }
  /// The speed and turn the escape asks for now (turn on the spot until facing the way, then
  /// along it), or nothing once it is over: 0.6 m along, at the corner, or after 8 s.
  [[nodiscard]] std::optional<std::pair<double, double>> drive(const Pose2& pose, double t, double max_turn_rps);

private:
  struct Escape {
    Vec2 aim{0, 0};   ///< the first corner of the free way to what the step heads for
    Vec2 from{0, 0};  ///< where the robot was when it set off along it
    double started_s = 0.0;
    bool driving = false;  ///< turned to the way, and now going along it
  };
  struct Track {
    Vec2 position;
    double turned_rad;  ///< the heading's change since the start, unwrapped
  };
  std::deque<Track> recent_track_;  ///< one a cycle, the last 5 s
  double turned_rad_ = 0.0;
  std::optional<Escape> escape_;
};

}  // namespace edi::behaviors
