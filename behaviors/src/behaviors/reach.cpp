#include "behaviors/reach.hpp"

#include "behaviors/common.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace edi::behaviors {

using detail::bearing_deg;
using detail::load;
using detail::occupied_cells;

Reach::Reach(const std::string& dir, const ControlSpace& space, std::string place, Vec2 fallback)
    : FuzzyBehavior("REACH(" + place + ")", load(dir, "reach.rules", space)),
      place_(std::move(place)),
      fallback_(fallback) {}

constexpr double kSensedReach_m = 3.0;  // REACH plans round what the grid holds this near

void Reach::update(const BehaviorInputs& in) {
  const Vec2 p = target_point(*in.descriptors, place_, fallback_);
  const Vec2 here = in.pose.position();
  // The way round what the map knows (a desk between the robot and the door): towards the
  // next corner of it, replanned every two seconds or when the target moves.
  Vec2 aim = p;
  if (in.paths && context_ > 0.05) {
    if (++since_plan_ >= 20 || (p - planned_for_).norm() > 0.3) {
      way_.clear();
      // Round what the sonars have found near by, too: the map's furniture may be off the
      // real one by the map's uncertainty, and a way round the map's corner then passes too
      // close to the real one. Pinned by "path grid: round what the sonars found where the
      // map does not have it, not round echoes off its walls".
      std::vector<Vec2> sensed;
      if (in.grid && in.plan_round_sensed) {
        const Vec2 r{kSensedReach_m, kSensedReach_m};
        occupied_cells(*in.grid, here, kSensedReach_m, {here - r, here + r},
                       [&](const Vec2& q) { sensed.push_back(q); });
      }
      const auto plan = [&](const Vec2& a, const Vec2& b) { return in.paths->path(a, b, sensed); };
      // A door is reached to be crossed: the way comes to it along its axis, from a point
      // some way out in front (where the room leaves space for one), and goes on through,
      // so that CROSS takes over a robot lined up with the opening, not one sliding along
      // its wall.
      if (!in.descriptors->place(place_))
        if (const DoorDescriptor* d = in.descriptors->door(place_)) {
          Vec2 n{-std::sin(d->wall_angle_rad), std::cos(d->wall_angle_rad)};
          if (n.dot(here - d->center) < 0) n = -n;  // toward the robot's side
          for (double out : {1.5, 1.0}) {
            const Vec2 front = d->center + out * n;
            if (n.dot(here - d->center) < out + 0.3 || !in.paths->free(front)) continue;
            way_ = plan(here, front);
            if (!way_.empty()) break;
          }
          way_.push_back(d->center - 0.8 * n);
        }
      if (way_.size() <= 1) way_ = plan(here, way_.empty() ? p : way_.back());
      planned_for_ = p;
      since_plan_ = 0;
      // A place is reached where the way ends: beside the spot when the spot itself is
      // not free (believed against real furniture, with the estimate off), rather than
      // circled for ever with KEEP-OFF turning the robot away. Pinned by "REACH: a spot the
      // sonars find against something is reached from beside it".
      goal_ = in.descriptors->place(place_) && !way_.empty() ? std::optional<Vec2>(way_.back()) : std::nullopt;
    }
    while (way_.size() > 1 && (way_.front() - here).norm() < 0.35) way_.erase(way_.begin());
    if (!way_.empty()) aim = way_.front();
  } else {
    way_.clear();
    planned_for_ = {1e9, 1e9};
    goal_.reset();
  }
  // A target behind: turn round the free way, not through the desk beside the robot.
  // Which way is chosen once, when the target first falls behind, and kept until it is
  // in front again (otherwise KEEP-OFF and REACH take turns turning it back and forth).
  double bearing = bearing_deg(in.pose, aim);
  if (std::abs(bearing) < 90)
    turn_sign_ = 0;
  else if (std::abs(bearing) > 110 && turn_sign_ == 0) {
    double left = 1e9, right = 1e9;
    for (const Vec2& q : in.recent->points()) {
      if (q.norm() > in.radius_m + 1.0 || q.x() < -in.radius_m) continue;  // what a turn sweeps the front past
      double& side = q.y() > 0 ? left : right;
      side = std::min(side, q.norm());
    }
    turn_sign_ = left >= right ? 1 : -1;
  }
  if (turn_sign_ != 0) bearing = turn_sign_ * std::abs(bearing);
  set("target_bearing_deg", bearing);
  set("target_distance_m", (goal_.value_or(p) - here).norm());
  set("target_miss_m", (aim - here).norm() * std::abs(std::sin(deg_to_rad(std::min(std::abs(bearing), 90.0)))));
  rules_mut().update_predicates();
}

double Reach::here() const {
  return rules().predicate_values()[static_cast<std::size_t>(rules().predicate("target_here"))];
}

}  // namespace edi::behaviors
