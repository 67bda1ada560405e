#include "edi/behaviors/stall_escape.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {
namespace {

constexpr std::size_t kStall = 50;  // cycles (5 s) within kStallBox_m of where it is ...
constexpr double kStallBox_m = 0.12;
constexpr double kStallTurn_rad = 0.8;  // ... and turned on the whole less than this: stalled
constexpr double kFacing_rad = 0.2;     // turned to within this of the way: go along it
constexpr double kGoOn_m = 0.6;         // this far along it, the plan has the robot again
constexpr double kEscapeFor_s = 8.0;    // at most this long in all
constexpr double kEscapeSpeed_mps = 0.15;
constexpr double kTurnGain = 2.0;  // rad/s of turn per rad of error

}  // namespace

void StallEscape::idle() {
  recent_track_.clear();
  escape_.reset();
}

bool StallEscape::stalled(const Vec2& here) {
  recent_track_.push_back({here, turned_rad_});
  if (recent_track_.size() > kStall) recent_track_.pop_front();
  if (recent_track_.size() < kStall) return false;
  // Turning round on the spot is going somewhere.
  if (std::abs(turned_rad_ - recent_track_.front().turned_rad) > kStallTurn_rad) return false;
  return std::all_of(recent_track_.begin(), recent_track_.end(),
                     [&](const Track& q) { return (q.position - here).norm() <= kStallBox_m; });
}

void StallEscape::start(const Vec2& aim, const Vec2& here, double t) { escape_ = Escape{aim, here, t, false}; }

std::optional<std::pair<double, double>> StallEscape::drive(const Pose2& pose, double t, double max_turn_rps) {
  if (!escape_) return std::nullopt;
  const Vec2 here = pose.position();
  const Vec2 to = escape_->aim - here;
  const double err = wrap_angle(std::atan2(to.y(), to.x()) - pose.theta_rad);
  if (!escape_->driving && std::abs(err) < kFacing_rad) {
    escape_->driving = true;
    escape_->from = here;
  }
  if ((escape_->driving && ((here - escape_->from).norm() > kGoOn_m || to.norm() < 0.2)) ||
      t - escape_->started_s > kEscapeFor_s) {
    idle();
    return std::nullopt;
  }
  const double turn = std::clamp(kTurnGain * err, -max_turn_rps, max_turn_rps);
  return std::pair{escape_->driving ? kEscapeSpeed_mps : 0.0, turn};
}

}  // namespace edi::behaviors
