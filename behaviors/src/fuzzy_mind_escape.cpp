// The way out of a stall. Behaviors blended by context have local minima: facing a jamb in
// a doorway, or a wall's corner at a junction, the step in charge turns the robot toward
// its way, KEEP-OFF (in context as soon as the wall is ahead) turns it back, and the robot
// stands turning to and fro until the executive's patience runs out a minute later. A round
// robot can always turn on the spot. Stalled (hardly moved or turned for 5 s) short of its goal,
// the robot turns in place to the first corner of the shortest free way on the map to what
// the step in charge heads for, goes on a little along it, and hands back to the plan.
// Pinned by "mind: stalled facing a jamb, the robot turns on the spot to the free way and
// goes on".
#include "edi/behaviors/fuzzy_mind.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {
namespace {

constexpr std::size_t kStall = 50;  // cycles (5 s) within kStallBox_m of where it is ...
constexpr double kStallBox_m = 0.12;
constexpr double kStallTurn_rad = 0.8;  // ... and turned on the whole less than this: stalled
constexpr double kAimAtLeast_m = 0.4;   // the way's first corner at least this far on
constexpr double kFacing_rad = 0.2;     // turned to within this of the way: go along it
constexpr double kGoOn_m = 0.6;         // this far along it, the plan has the robot again
constexpr double kEscapeFor_s = 8.0;    // at most this long in all
constexpr double kEscapeSpeed_mps = 0.15;
constexpr double kTurnGain = 2.0;  // rad/s of turn per rad of error

}  // namespace

std::optional<Command> FuzzyMind::escape(const Perception& p) {
  const Plan* leg = current_leg();
  const Vec2 here = odometry_.pose().position();
  turned_rad_ += p.odometry.dtheta_rad;
  if (!planner_ || !leg || phase_ == Phase::waiting || predicate(leg->goal) > 0.5) {
    recent_track_.clear();
    escape_.reset();
    return std::nullopt;
  }
  if (!escape_) {
    recent_track_.push_back({here, turned_rad_});
    if (recent_track_.size() > kStall) recent_track_.pop_front();
    if (recent_track_.size() < kStall) return std::nullopt;
    // Turning round on the spot is going somewhere.
    if (std::abs(turned_rad_ - recent_track_.front().turned_rad) > kStallTurn_rad) return std::nullopt;
    for (const Track& q : recent_track_)
      if ((q.position - here).norm() > kStallBox_m) return std::nullopt;
    // The step in charge (with KEEP-OFF alone in context, the furthest step reached); at
    // the goal's STILL, no escape.
    const PlanStep* step = step_in_charge(*leg, 0.1);
    if (!step) step = &leg->steps[std::min(step_reached_, leg->steps.size() - 1)];
    if (step->behavior == "STILL") return std::nullopt;
    const Vec2 target = step_target(*step, here);
    Vec2 aim = target;
    for (const Vec2& c : paths_.path(here, target)) {
      aim = c;
      if ((c - here).norm() >= kAimAtLeast_m) break;
    }
    if ((aim - here).norm() < 0.05) return std::nullopt;
    escape_ = Escape{aim, here, p.time_s, false};
    note({MindEvent::Kind::stalled, {}, {}});
  }
  const Vec2 to = escape_->aim - here;
  const double err = wrap_angle(std::atan2(to.y(), to.x()) - odometry_.pose().theta_rad);
  if (!escape_->driving && std::abs(err) < kFacing_rad) {
    escape_->driving = true;
    escape_->from = here;
  }
  if ((escape_->driving && ((here - escape_->from).norm() > kGoOn_m || to.norm() < 0.2)) ||
      p.time_s - escape_->started_s > kEscapeFor_s) {
    escape_.reset();
    recent_track_.clear();
    return std::nullopt;
  }
  const double turn = std::clamp(kTurnGain * err, -setup_.body.max_turn_rps, setup_.body.max_turn_rps);
  return velocity_layer(escape_->driving ? kEscapeSpeed_mps : 0.0, turn);
}

}  // namespace edi::behaviors
