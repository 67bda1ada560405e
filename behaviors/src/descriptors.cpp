#include "edi/behaviors/descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

namespace edi::behaviors {
namespace {

constexpr double kLeafGap_m = 0.2;  // a shut leaf's echoes, along it, leave no wider gap than this
// Difference of two undirected line angles, in [0, pi/2].
double line_angle_diff(double a, double b) {
  const double d = std::abs(std::remainder(a - b, std::numbers::pi));
  return d;
}
}  // namespace

Descriptors::Descriptors(const PriorMap& map, AnchoringDef def) : def_(def) {
  for (const auto& p : map.places) {
    places_.push_back({p.id, p.kind, p.rect, "", 0.0, p.rect.center()});
    if (p.kind != PlaceKind::corridor) continue;
    const bool along_x = p.rect.width() >= p.rect.height();
    const double axis = (along_x ? 0.0 : std::numbers::pi / 2) + p.angle_rad;
    const double width = along_x ? p.rect.height() : p.rect.width();
    corridors_.push_back({p.id, p.rect.center(), axis, width, p.rect, p.rect.center(), axis, {}, width});
  }
  for (auto& p : places_) {
    if (p.kind != PlaceKind::spot) continue;
    for (const auto& c : corridors_) {
      // Inside the corridor as the map draws it (which may be rotated): within its width.
      const double across = Vec2(-std::sin(c.axis_rad), std::cos(c.axis_rad)).dot(p.rect.center() - c.point);
      if (c.area.contains(p.rect.center()) && std::abs(across) <= c.width_m / 2) {
        p.corridor = c.id;
        p.across_m = across;
      }
    }
  }
  for (const auto& d : map.doors) {
    DoorDescriptor dd{d.id,
                      d.at,
                      d.wall_angle_rad,
                      d.width_m,
                      d.position_known,
                      d.state,
                      d.wall_angle_rad,
                      d.at,
                      d.at,
                      Vec2{0, 0},
                      false,
                      {},
                      {}};
    std::tie(dd.span_a, dd.span_b) = door_stretch(map, d);
    dd.onto_wall = door_on_wall(map, d) - d.at;
    doors_.push_back(dd);
  }
}

double depth_in(const Rect& r, const Vec2& p) {
  const double d = r.distance(p);
  return d > 0 ? -d : std::min({p.x() - r.x0, r.x1 - p.x(), p.y() - r.y0, r.y1 - p.y()});
}

Vec2 door_normal_into(const DoorDescriptor& d, const MapDoor& md, const Rect& place) {
  const Vec2 n{-std::sin(d.wall_angle_rad), std::cos(d.wall_angle_rad)};
  const Vec2 mapped{-std::sin(md.wall_angle_rad), std::cos(md.wall_angle_rad)};
  const Vec2 side = mapped.dot(place.center() - md.at) >= 0 ? mapped : Vec2(-mapped);
  return n.dot(side) >= 0 ? n : Vec2(-n);
}

double corridor_depth(const CorridorDescriptor& c, const Vec2& p) {
  const Rect& r = c.area;
  const Vec2 n{-std::sin(c.axis_rad), std::cos(c.axis_rad)};
  const bool along_x = std::abs(std::cos(c.axis_rad)) >= std::abs(std::sin(c.axis_rad));
  const double along = along_x ? std::min(p.x() - r.x0, r.x1 - p.x()) : std::min(p.y() - r.y0, r.y1 - p.y());
  return std::max(depth_in(r, p), std::min(along, c.width_m / 2 - std::abs(n.dot(p - c.point))));
}

void Descriptors::anchor(const Percepts& percepts, const Pose2& pose, const std::optional<PoseKnown>& known) {
  for (auto& c : corridors_) {
    bool hit = false;
    if (percepts.corridor && def_.enabled) {
      const auto& pc = *percepts.corridor;
      const double axis = pose.theta_rad + pc.axis_rad;
      const Vec2 n_robot{-std::sin(pc.axis_rad), std::cos(pc.axis_rad)};
      const Vec2 point = pose.position() + rotate(pc.offset_m * n_robot, pose.theta_rad);
      const Vec2 n{-std::sin(c.axis_rad), std::cos(c.axis_rad)};
      bool agrees = line_angle_diff(axis, c.axis_rad) < def_.corridor.angle_rad &&
                    std::abs((point - c.point).dot(n)) < def_.corridor.offset_m;
      if (known) {
        const Vec2 mn{-std::sin(c.map_axis_rad), std::cos(c.map_axis_rad)};
        agrees =
            line_angle_diff(axis, c.map_axis_rad) <
                std::min(def_.corridor.angle_rad, known->half_theta_rad + deg_to_rad(2)) &&
            std::abs((point - c.map_point).dot(mn)) < std::min(def_.corridor.offset_m, known->half_position_m + 0.3);
      }
      // As wide as the map has it, give or take its errors: not as wide as the last match
      // (a person standing in the corridor makes a narrower one with the far wall, and
      // match by match the descriptor had narrowed to 1.4 m of a 2.4 m corridor).
      if (agrees && std::abs(pc.width_m - c.map_width_m) < def_.corridor.width_m &&
          c.area.distance(pose.position()) < 1.0) {
        // Keep the descriptor's point near the robot so the area test stays meaningful.
        c.point = point;
        c.axis_rad = axis;
        c.width_m = pc.width_m;
        c.anchor.matched();
        hit = true;
        carry_spots(c, pose);
      }
    }
    // Only one wall in view (people or a cart hide the other): the corridor is as
    // wide as it was last seen, so that wall alone places the centerline across. This is not a
    // match (the corridor itself is not seen, and SENSE still looks for it); it keeps the
    // lanes FOLLOW picks between a wall and what stands beside it off that wall by what
    // the map's corridor, drawn up to a few tenths off its walls, would make them.
    if (!hit && def_.enabled) hold_to_wall(c, percepts, pose, known);
    if (!hit) c.anchor.unmatched(def_);
  }
  for (auto& d : doors_) {
    bool hit = false;
    for (const auto& pd : percepts.doors) {
      if (!def_.enabled) break;
      const Vec2 center = pose.position() + rotate(pd.center, pose.theta_rad);
      const double angle = pose.theta_rad + pd.wall_angle_rad;
      if (line_angle_diff(angle, d.map_wall_angle_rad) > def_.door.angle_rad)
        continue;  // the map's wall, not a drifted one
      const double dist = (center - d.center).norm();
      if (dist > def_.door.distance_m && (d.position_known || d.found)) continue;  // once found, a door stays put
      if (!d.position_known) {
        // On its stretch of wall: along it within the stretch, across it as near as the
        // estimate's drift allows.
        const Vec2 s = d.span_b - d.span_a;
        const double len = s.norm();
        const Vec2 u = len > 1e-9 ? Vec2(s / len) : unit(d.wall_angle_rad);
        const double t = u.dot(center - d.span_a);
        if (t < -0.3 || t > len + 0.3 || std::abs(Vec2(-u.y(), u.x()).dot(center - d.span_a)) > def_.door.distance_m)
          continue;
      }
      d.center = center;
      d.found = true;
      // A line's angle is only defined modulo pi: keep the descriptor's direction, which is
      // what tells CROSS which way is through.
      d.wall_angle_rad += std::remainder(angle - d.wall_angle_rad, std::numbers::pi);
      d.width_m = pd.width_m;
      d.anchor.matched();
      hit = true;
      break;
    }
    if (!hit) d.anchor.unmatched(def_.door.grace_cycles, def_.door.decay);
    // Believed closed on evidence that lasts a second: a person walking through the opening
    // looks like a leaf for a cycle or two. Pinned by "anchoring: wall where the map has a
    // door is a door seen closed, when it lasts".
    if (def_.enabled && d.position_known && seen_closed(d, percepts, pose))
      d.closed.seen(def_.door.closed_rise);
    else
      d.closed.unmatched(def_);
  }
}

void Descriptors::carry_spots(const CorridorDescriptor& c, const Pose2& pose) {
  // Spots in this corridor keep their place across it: onto the anchored centerline.
  const Vec2 dir = unit(c.axis_rad), left = left_normal(dir);
  for (auto& p : places_) {
    if (p.corridor != c.id) continue;
    // Only near the robot: a wall fitted over a few metres says little of where the
    // centerline is twenty metres on (a degree there is a third of a metre).
    if ((p.map_center - pose.position()).norm() > 4.0) continue;
    // Projected from the map's position, not the last one: repeated small turns of the
    // axis would otherwise creep the spot toward the robot.
    const Vec2 old = p.rect.center();
    const Vec2 moved = c.point + dir * dir.dot(p.map_center - c.point) + left * p.across_m;
    p.rect = {p.rect.x0 + moved.x() - old.x(), p.rect.y0 + moved.y() - old.y(), p.rect.x1 + moved.x() - old.x(),
              p.rect.y1 + moved.y() - old.y()};
  }
}

void Descriptors::hold_to_wall(CorridorDescriptor& c, const Percepts& percepts, const Pose2& pose,
                               const std::optional<PoseKnown>& known) {
  if (c.area.distance(pose.position()) > 0.3) return;  // in the corridor (give or take the map's error), not beside it
  const Vec2 n{-std::sin(c.axis_rad), std::cos(c.axis_rad)};
  // Half the width last seen, not the map's: walls are fitted a little inside their surfaces
  // (the cone), and the centerline is where a corridor percept would put it.
  const double robot_l = n.dot(pose.position() - c.point), half = c.width_m / 2;
  if (std::abs(robot_l) > half) return;
  std::optional<double> best;  // the shift across that puts the centerline half the width off the wall
  for (const auto& w : percepts.walls) {
    if (line_angle_diff(pose.theta_rad + w.angle_rad, c.axis_rad) > def_.corridor.one_wall_angle_rad) continue;
    if ((w.b - w.a).norm() < def_.corridor.one_wall_length_m) continue;
    const Vec2 mid = pose.position() + rotate((w.a + w.b) / 2, pose.theta_rad);
    const double l = n.dot(mid - c.point);
    // A wall the robot has room to stand off: the far side of a person passed close is not.
    if (std::abs(l - robot_l) < 0.3) continue;
    const double expected = l > robot_l ? half : -half, shift = l - expected;
    // Near where the descriptor has that wall, and, the pose known, where the map has it:
    // a row of people and a cart some way before the far wall is not the wall. Pinned by
    // "anchoring: one wall alone holds the centerline across, without anchoring the
    // corridor".
    if (std::abs(shift) > def_.corridor.one_wall_offset_m) continue;
    if (known &&
        std::abs(n.dot(mid - c.map_point) - expected) > std::min(def_.corridor.offset_m, known->half_position_m + 0.3))
      continue;
    if (!best || std::abs(shift) < std::abs(*best)) best = shift;
  }
  if (!best) return;
  c.point += *best * n;
  carry_spots(c, pose);
}

bool Descriptors::seen_closed(const DoorDescriptor& d, const Percepts& percepts, const Pose2& pose) const {
  // A wall percept along the door's wall, with echoes across the middle of the opening.
  // The leaf stands in the wall: sought on the map's wall line, not at the map's door,
  // which may be off it (each has its own error).
  const Vec2 c = rotate(d.center + d.onto_wall - pose.position(), -pose.theta_rad);  // robot frame
  const double wall_angle = d.wall_angle_rad - pose.theta_rad;
  for (const auto& w : percepts.walls) {
    if (line_angle_diff(w.angle_rad, wall_angle) > def_.door.angle_rad) continue;
    const Vec2 dir = unit(w.angle_rad), n = left_normal(dir);
    if (std::abs(c.dot(n) - w.rho_m) > def_.door.leaf_offset_m) continue;
    // Echoes across the opening on both sides of its middle: a leaf spans it, while an open
    // door believed a little off its place (a drifting estimate) shows wall on one side only.
    // Only where no jamb's echo can be smeared to from here (half a cone's width at the
    // door's range, in from each jamb): from further, an open door looks shut. Pinned by
    // "anchoring: an open door seen from across the room is not seen closed".
    const double smear = c.norm() * std::tan(def_.door.sonar_cone_rad / 2);
    const double t = c.dot(dir), half = d.width_m / 2 - std::max(0.1, smear);
    if (half < 0.1) continue;
    int before = 0, after = 0;
    for (double a : w.along) {
      if (a > t - half && a < t - 0.05) ++before;
      if (a < t + half && a > t + 0.05) ++after;
    }
    if (before < 3 || after < 3) continue;
    // And across the whole of it, with no gap wider than a leaf's echoes leave: a person in
    // one side of the doorway gives echoes on both sides of its middle (theirs, and a
    // jamb's smeared in), and leaves a stretch of the opening bare, where a leaf leaves none.
    // (`along` is sorted.) Pinned by "anchoring: a person in one side of an open doorway is
    // not its door seen closed".
    double last = t - half, gap = 0.0;
    for (double a : w.along) {
      if (a <= t - half || a >= t + half) continue;
      gap = std::max(gap, a - last);
      last = a;
    }
    gap = std::max(gap, t + half - last);
    if (gap <= kLeafGap_m) return true;
  }
  return false;
}

CorridorDescriptor* Descriptors::corridor(const std::string& id) {
  return const_cast<CorridorDescriptor*>(std::as_const(*this).corridor(id));
}

const CorridorDescriptor* Descriptors::corridor(const std::string& id) const {
  for (const auto& c : corridors_)
    if (c.id == id) return &c;
  return nullptr;
}

DoorDescriptor* Descriptors::door(const std::string& id) {
  for (auto& d : doors_)
    if (d.id == id) return &d;
  return nullptr;
}
const DoorDescriptor* Descriptors::door(const std::string& id) const {
  for (const auto& d : doors_)
    if (d.id == id) return &d;
  return nullptr;
}
const PlaceDescriptor* Descriptors::place(const std::string& id) const {
  for (const auto& p : places_)
    if (p.id == id) return &p;
  return nullptr;
}
std::optional<Vec2> Descriptors::door_center(const std::string& id) const {
  for (const auto& d : doors_)
    if (d.id == id) return d.position_known || d.found ? std::optional<Vec2>(d.center) : std::nullopt;
  return std::nullopt;
}

bool Descriptors::recenter_spot(const std::string& id, const Vec2& center) {
  for (auto& p : places_) {
    if (p.id != id || p.kind != PlaceKind::spot) continue;
    const Vec2 d = center - p.rect.center();
    p.rect = {p.rect.x0 + d.x(), p.rect.y0 + d.y(), p.rect.x1 + d.x(), p.rect.y1 + d.y()};
    // Re-anchoring its corridor projects it from here on, at this offset across.
    p.map_center = center;
    for (const auto& c : corridors_)
      if (c.id == p.corridor) p.across_m = Vec2(-std::sin(c.axis_rad), std::cos(c.axis_rad)).dot(center - c.point);
    return true;
  }
  return false;
}

double Descriptors::closed(const std::string& id) const {
  for (const auto& d : doors_)
    if (d.id == id) return d.closed.degree;
  return 0.0;
}

double Descriptors::anchored(const std::string& id) const {
  for (const auto& c : corridors_)
    if (c.id == id) return c.anchor.degree;
  for (const auto& d : doors_)
    if (d.id == id) return d.anchor.degree;
  return 0.0;
}

}  // namespace edi::behaviors
