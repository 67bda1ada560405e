#include "behaviors/cross.hpp"

#include "behaviors/common.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace edi::behaviors {

using detail::bearing_deg;
using detail::free_span;
using detail::load;
using detail::occupied_cells;

Cross::Cross(const std::string& dir, const ControlSpace& space, std::string door, Vec2 hint)
    : FuzzyBehavior("CROSS(" + door + ")", load(dir, "cross.rules", space)), door_(std::move(door)), hint_(hint) {}

constexpr double kWallBand_m = 0.55;  // CROSS: how far off the descriptor's line a door's wall is sought

void Cross::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  if (!d) {
    set("aim_bearing_deg", 0.0);
    set("door_m", 0.0);
    rules_mut().update_predicates();
    return;
  }
  // The crossing direction: the door's normal, toward the area the plan's step leads into;
  // without a step (a hand-written plan), away from the side the robot came from. That
  // side, taken from the door's line alone, is wrong where the robot first sees the door
  // from beyond its line but outside its room (down the main corridor, for a door on a
  // branch's side wall) and then comes round to it.
  Vec2 n{-std::sin(d->wall_angle_rad), std::cos(d->wall_angle_rad)};
  const double along_now = n.dot(in.pose.position() - d->center);
  if (beyond_)
    side_ = n.dot(*beyond_ - d->center) >= 0 ? 1 : -1;
  else if (side_ == 0)
    side_ = along_now <= 0 ? 1 : -1;
  n *= side_;
  // The opening as the grid shows it, close in front: the jambs are cells on the wall's
  // line left and right of the descriptor; the robot aims through the middle of the free
  // stretch between them, not where the descriptor (a door the map has off its place, not
  // yet seen from the side) says.
  const Vec2 u{-n.y(), n.x()};
  Vec2 center = d->center;
  const double before = -n.dot(in.pose.position() - d->center);
  // Away from the door, or through it: what the grid showed of the opening is forgotten.
  // Not in the doorway, where the jambs are beside the robot and no longer sought: there,
  // going back to the descriptor's centre (the map's door, which may be off) turns the
  // robot into the jamb. Pinned by "CROSS: in the doorway, keeps to the opening it saw
  // rather than the map's door".
  if (before < -0.5 || before > 2.5) opening_.reset();
  if (in.grid && before > 0.2 && before < 2.0 && n.dot(unit(in.pose.theta_rad)) > std::cos(deg_to_rad(50))) {
    // The wall's line is looked for as far either side of the descriptor's as the map's
    // error and the estimate's together may put it (kWallBand_m): the jambs are the cells
    // on the line most of them lie on, near their median depth. Pinned by "CROSS: finds
    // the opening on a wall 0.4 m beyond where the descriptor has it".
    std::vector<Vec2> cells;  // (along the wall, across it)
    occupied_cells(*in.grid, in.pose.position(), 2.5,
                   {d->center - kWallBand_m * n - 1.2 * u, d->center - kWallBand_m * n + 1.2 * u,
                    d->center + kWallBand_m * n - 1.2 * u, d->center + kWallBand_m * n + 1.2 * u},
                   [&](const Vec2& p) {
                     const double depth = n.dot(p - d->center), t = u.dot(p - d->center);
                     if (std::abs(depth) <= kWallBand_m && std::abs(t) <= 1.2 && depth > -before)
                       cells.emplace_back(t, depth);
                   });
    std::vector<std::pair<double, double>> jambs;
    bool left = false, right = false;
    if (!cells.empty()) {
      std::vector<double> depths;
      for (const Vec2& c : cells) depths.push_back(c.y());
      std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
      const double line = depths[depths.size() / 2];
      const double grow = in.radius_m + 0.02;
      for (const Vec2& c : cells) {
        if (std::abs(c.y() - line) > 0.25) continue;
        jambs.emplace_back(c.x() - grow, c.x() + grow);
        (c.x() > 0 ? left : right) = true;
      }
    }
    if (left && right)
      if (const auto span = free_span(std::move(jambs), -1.2, 1.2, 0.0, 0.0);
          span && std::abs((span->lo + span->hi) / 2) < 0.5)
        opening_ = (span->lo + span->hi) / 2;
  }
  // Turned toward the opening past 50 deg, the jambs are not looked for: the opening stays
  // where it was seen. Going back to the descriptor's centre there would turn the robot
  // back across 50 deg, and it would chatter there in front of a door the map has off its
  // place. Pinned by "CROSS: aims through the opening the grid shows, not where the map
  // put the door".
  if (opening_) center += u * *opening_;
  const double along = n.dot(in.pose.position() - center);  // < 0 before the door
  const double lateral = u.dot(in.pose.position() - center);
  // Off the axis and still before the door: aim at a point on the axis ahead, half the way
  // to the door and at least 0.35 m on (so that close in it is never beside or behind the
  // robot, which would turn it round); on the axis, aim through the opening. Pinned by
  // "CROSS: close before the door and a little off its axis, aims on ahead, not back".
  // Far to the side (a door down the corridor), the point is nearer, a quarter of the way
  // to the door per metre off the axis: the robot nears the door at the wall's distance
  // and turns in when nearly abreast, where its side sonars have found the door and the
  // wall is not beside it for KEEP-OFF to turn it away. Pinned by "CROSS: a door well to
  // one side is neared at the wall's distance, not slanting in to the wall".
  Vec2 aim = center + 1.0 * n;
  if (along < -0.3 && std::abs(lateral) > 0.12)
    aim = center + (along + std::min(std::max(0.35, 0.5 * -along), 0.25 * -along / std::abs(lateral))) * n;
  set("aim_bearing_deg", bearing_deg(in.pose, aim));
  set("door_m", (in.pose.position() - center).norm());
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
