#include "behaviors/follow.hpp"

#include "behaviors/common.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace edi::behaviors {

using detail::free_span;
using detail::load;
using detail::occupied_cells;
using detail::widest_gap;

Follow::Follow(const std::string& dir, const ControlSpace& space, std::string corridor, Vec2 toward)
    : FuzzyBehavior("FOLLOW(" + corridor + ")", load(dir, "follow.rules", space)),
      corridor_(std::move(corridor)),
      toward_(toward) {}

constexpr double kLaneSought_deg = 50.0;  // the lane is sought while the robot heads this near the corridor's way ...
constexpr double kLaneKept_deg = 80.0;    // ... or this near while passing something ...
constexpr double kCloseAhead_m = 1.5;     // ... this close ahead (or beside: from 0.8 m behind)
constexpr double kBodyDepth_m = 0.5;      // how far a body goes on behind the face the sonars see: a person, a cart

double Follow::free_lane(const BehaviorInputs& in, const CorridorDescriptor& c, const Vec2& dir, const Vec2& n) {
  // Lateral positions across the corridor (positive left of `dir`, 0 on the centerline)
  // where the robot's centre fits: inside the walls, and off everything ahead that is not
  // a wall (a person, a cart), grown by the robot's radius and a little. The lane is the
  // middle of the free interval: as far from either side as it allows (the centerline of
  // an empty corridor; between the wall and a person, half-way).
  // What is ahead comes from the occupancy grid, not from single echoes: a cone 25 deg
  // wide puts an echo on its axis up to a metre off the thing that returned it, and only
  // hits seen again, and not crossed by later beams, stand. Cells near the map's walls are
  // the walls (a jamb, a closed door's leaf, a wall seen askew), and the lane is sought
  // only while the robot runs along the corridor, not while it turns into it.
  if (!in.grid) return lane_ = 0.0;
  // Things ahead are grown by the robot's radius and 0.1 m: a person is to be passed with
  // that clearance at least (a level's min_clearance_people_m is 0.1 by default). No more:
  // the grid already shows a body wider than it is on the robot's side, by the cones'
  // smear (a person 0.5 m across is 0.8-1.1 m in the grid), and a wider growth closes the
  // lane on the robot's own side. Pinned by "FOLLOW: beside a person, takes the wide side
  // rather than a slot without clearance".
  const double half = c.width_m / 2 - 0.075, bound = half - in.radius_m, grow = in.radius_m + 0.10;
  // Running along it means heading within 50 deg of its way, or within 80 while passing
  // something close ahead: sidestepping round a person in the corridor turns the robot
  // past 50 deg, and the lane must hold there or the robot goes back to the centerline,
  // into the person. Turning into the corridor (out of a doorway, round a corner) with
  // nothing close, 50: a wider angle swings the robot wide as it turns in. Pinned by
  // "FOLLOW: turned 60 deg off its way beside a person close ahead, it keeps to the lane
  // past them".
  const double off = std::abs(wrap_angle(std::atan2(dir.y(), dir.x()) - in.pose.theta_rad));
  const bool was_close = std::exchange(passing_close_, false);  // this cycle's scan sets it again
  if (off > deg_to_rad(kLaneKept_deg) || (!was_close && off > deg_to_rad(kLaneSought_deg))) return lane_ = 0.0;
  std::vector<std::pair<double, double>> body;  // across the corridor, what the bodies seen take
  const double robot_l = n.dot(in.pose.position() - c.point);
  // (Ahead, and alongside: from 0.8 m behind to 3.5 m ahead, and `side` off the centerline.)
  const double side = half - 0.45;
  const Vec2 foot = in.pose.position() - (robot_l * n);  // the robot's foot on the centerline
  if (side >= 0)
    occupied_cells(
        *in.grid, in.pose.position(), 4.0,
        {foot - 0.8 * dir - side * n, foot - 0.8 * dir + side * n, foot + 3.5 * dir - side * n,
         foot + 3.5 * dir + side * n},
        [&](const Vec2& p) {
          const double s = dir.dot(p - in.pose.position()), l = n.dot(p - c.point);
          if (s < -0.8 || s > 3.5 || std::abs(l) > side) return;
          // The map explains it: a wall, a jamb, within what a cone this far away may put an
          // echo off its surface (a quarter of the range).
          if (in.paths && in.paths->clearance(p) + in.radius_m < 0.25 * (p - in.pose.position()).norm() + 0.1) return;
          // An echo is the near face of a body: the body goes on behind it, away from the robot
          // along the beam (the far side of a cart is never seen, and the strip behind its face
          // is not free). Across the corridor that is the whole depth for what is abeam, and
          // little for what is straight ahead: a person's face seen head-on does not make the
          // strip beside the person a body.
          const double depth = kBodyDepth_m * std::abs(l - robot_l) / std::max(0.1, (p - in.pose.position()).norm());
          if (l >= robot_l)
            body.emplace_back(l, l + depth);
          else
            body.emplace_back(l - depth, l);
          if (s < kCloseAhead_m) passing_close_ = true;
        });
  std::vector<std::pair<double, double>> blocked;
  blocked.reserve(body.size());
  for (const auto& [a, b] : body) blocked.emplace_back(a - grow, b + grow);
  if (const auto span = free_span(std::move(blocked), -bound, bound, lane_, robot_l))
    return lane_ = (span->lo + span->hi) / 2;
  // No lane with the clearance wanted: the one with the most there is, half-way between
  // the bodies (or a body and a wall) furthest apart, when the robot fits there at all (a
  // gap of 0.9 m between a person and the wall is 0.2 m each side). The echoes are smeared
  // over the cone, and what is seen reaches further than the body: the middle is the
  // safest guess.
  if (const auto gap = widest_gap(std::move(body), -half, half); gap && (gap->hi - gap->lo) / 2 > in.radius_m)
    return lane_ = (gap->lo + gap->hi) / 2;
  // No way past: keep to the last lane (KEEP-OFF has what is close), not the centerline,
  // which runs into what blocks the corridor.
  return lane_;
}

void Follow::update(const BehaviorInputs& in) {
  const CorridorDescriptor* c = in.descriptors->corridor(corridor_);
  double axis = c ? c->axis_rad : in.pose.theta_rad;
  Vec2 dir = unit(axis);
  if (dir.dot(toward_ - in.pose.position()) < 0) {
    axis += std::numbers::pi;
    dir = -dir;
  }
  const Vec2 n{-dir.y(), dir.x()};
  // The lane: the centerline, or beside it where something stands on it.
  set("lane_offset_m", c ? free_lane(in, *c, dir, n) + n.dot(c->point - in.pose.position()) : 0.0);
  // How far the lane is off the centerline: something stands in the corridor, and the
  // lane passes it.
  set("lane_shift_m", c ? std::abs(lane_) : 0.0);
  set("lane_angle_deg", rad_to_deg(wrap_angle(axis - in.pose.theta_rad)));
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
