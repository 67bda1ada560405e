// Input computation for each fuzzy behavior. The rules themselves are in behaviors/rules/.
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <utility>

#ifndef EDI_RULES_DIR
#define EDI_RULES_DIR "behaviors/rules"
#endif

namespace edi::behaviors {
namespace {

RuleSet load(const std::string& dir, const char* file, const ControlSpace& space) { return load_rules(dir + "/" + file, space); }

double bearing_deg(const Pose2& pose, const Vec2& p) {
  const Vec2 d = p - pose.position();
  return rad_to_deg(wrap_angle(std::atan2(d.y(), d.x()) - pose.theta_rad));
}

}  // namespace

std::string default_rules_dir() {
  if (const char* env = std::getenv("EDI_RULES_DIR"); env && *env) return env;
  return EDI_RULES_DIR;
}

Sectors sectors(const SensingMemory& memory, double radius_m) {
  Sectors s;
  for (const Vec2& p : memory.points()) {
    const double a = rad_to_deg(std::atan2(p.y(), p.x()));
    const double d = std::max(0.0, p.norm() - radius_m);
    if (a >= 0 && a < 40) s.front_left_m = std::min(s.front_left_m, d);
    else if (a < 0 && a > -40) s.front_right_m = std::min(s.front_right_m, d);
    // The side arcs reach past abeam, to 100 deg: a long wall is always in view at 40-80
    // deg, a person being passed only until it is abreast. With the arcs ending at 80 deg,
    // KEEP-OFF then eased the robot off the wall into the person (coffee_run, smoker-3).
    else if (a >= 40 && a < 100) s.left_m = std::min(s.left_m, d);
    else if (a <= -40 && a > -100) s.right_m = std::min(s.right_m, d);
  }
  return s;
}

void FuzzyBehavior::set(const char* input, double value) {
  const int i = rules_.input(input);
  if (i < 0) throw RuleError(rules_.file(), 1, 1, std::string("the rules do not declare the input '") + input + "' that " + name_ + " sets");
  rules_.set_input(i, value);
}

KeepOff::KeepOff(const std::string& dir, const ControlSpace& space) : FuzzyBehavior("KEEP-OFF", load(dir, "keep_off.rules", space)) {}

void KeepOff::update(const BehaviorInputs& in) {
  const Sectors s = in.sectors ? *in.sectors : sectors(*in.recent, in.radius_m);
  set("front_left_m", s.front_left_m);
  set("front_right_m", s.front_right_m);
  set("left_m", s.left_m);
  set("right_m", s.right_m);
  set("balance_m", (s.front_left_m + s.left_m) - (s.front_right_m + s.right_m));
  set("side_balance_m", s.left_m - s.right_m);
  rules_mut().update_predicates();
}

Follow::Follow(const std::string& dir, const ControlSpace& space, std::string corridor, Vec2 toward)
    : FuzzyBehavior("FOLLOW(" + corridor + ")", load(dir, "follow.rules", space)), corridor_(std::move(corridor)), toward_(toward) {}

namespace {

// Occupied cells of the occupancy grid within `reach_m` of the robot, each with a neighbour
// (a cell alone is a stray echo: a person, a cart or a jamb fills a few), calling
// `f(point)` for each. Only cells about the corners `region` are looked at: the caller's
// `f` takes nothing outside them (a cell's margin is kept for rounding).
template <class F>
void occupied_cells(const OccupancyGrid& grid, const Vec2& around, double reach_m, std::initializer_list<Vec2> region, F f) {
  const auto& g = grid.def();
  const Vec2 o = grid.origin();
  const auto at = [&](int i, int j) { return grid.cells()[static_cast<std::size_t>(j) * g.cells + i]; };
  const int reach = static_cast<int>(std::ceil(reach_m / g.cell_m));
  const auto cell_of = [&](double x, double from) { return static_cast<int>(std::floor((x - from) / g.cell_m)); };
  const int ci = cell_of(around.x(), o.x()), cj = cell_of(around.y(), o.y());
  int i0 = std::max(0, ci - reach), i1 = std::min(g.cells - 1, ci + reach), j0 = std::max(0, cj - reach), j1 = std::min(g.cells - 1, cj + reach);
  Vec2 lo = *region.begin(), hi = lo;
  for (const Vec2& c : region) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  i0 = std::max(i0, cell_of(lo.x(), o.x()) - 1), i1 = std::min(i1, cell_of(hi.x(), o.x()) + 1);
  j0 = std::max(j0, cell_of(lo.y(), o.y()) - 1), j1 = std::min(j1, cell_of(hi.y(), o.y()) + 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (at(i, j) < 0.5f) continue;
      int neighbours = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int u = i + di, v = j + dj;
          if ((di || dj) && u >= 0 && v >= 0 && u < g.cells && v < g.cells && at(u, v) >= 0.5f) ++neighbours;
        }
      if (neighbours > 0) f(o + Vec2((i + 0.5) * g.cell_m, (j + 0.5) * g.cell_m));
    }
}

struct Span {
  double lo = 0, hi = 0;
};

// The stretches of [lo, hi] left between the `taken` spans, in order.
std::vector<Span> free_gaps(std::vector<std::pair<double, double>> taken, double lo, double hi) {
  std::sort(taken.begin(), taken.end());
  std::vector<Span> out;
  double from = lo;
  for (const auto& [a, b] : taken) {
    if (std::min(a, hi) > from) out.push_back({from, std::min(a, hi)});
    from = std::max(from, b);
  }
  if (hi > from) out.push_back({from, hi});
  return out;
}

// The free stretch of [lo, hi] between the blocked spans: the one holding `keep`, else the
// nearest to `near`, a wider one rather than a narrower (up to a metre); nothing when none
// is left.
std::optional<Span> free_span(std::vector<std::pair<double, double>> blocked, double lo, double hi, double keep, double near) {
  std::optional<Span> best;
  double best_cost = 1e9;
  for (const Span& g : free_gaps(std::move(blocked), lo, hi)) {
    if (g.hi - g.lo < 0.05) continue;
    const double cost = (keep >= g.lo && keep <= g.hi ? -1.0 : 0.0) + std::max({0.0, g.lo - near, near - g.hi}) - 0.5 * std::min(g.hi - g.lo, 1.0);
    if (cost < best_cost) best_cost = cost, best = g;
  }
  return best;
}

// The widest stretch of [lo, hi] between the `taken` spans, the first of equals; nothing
// when they cover it.
std::optional<Span> widest_gap(std::vector<std::pair<double, double>> taken, double lo, double hi) {
  std::optional<Span> best;
  for (const Span& g : free_gaps(std::move(taken), lo, hi))
    if (!best || g.hi - g.lo > best->hi - best->lo) best = g;
  return best;
}

}  // namespace

constexpr double kLaneSought_deg = 50.0;  // the lane is sought while the robot heads this near the corridor's way ...
constexpr double kLaneKept_deg = 80.0;    // ... or this near while passing something ...
constexpr double kCloseAhead_m = 1.5;     // ... this close ahead (or beside: from 0.8 m behind)
constexpr double kBodyDepth_m = 0.5;  // how far a body goes on behind the face the sonars see: a person, a cart

double Follow::free_lane(const BehaviorInputs& in, const CorridorDescriptor& c, const Vec2& dir, const Vec2& n) {
  // Lateral positions across the corridor (positive left of `dir`, 0 on the centerline)
  // where the robot's centre fits: inside the walls, and off everything ahead that is not
  // a wall (a smoker, a cart), grown by the robot's radius and a little. The lane is the
  // middle of the free interval: as far from either side as it allows (the centerline of
  // an empty corridor; between the wall and a smoker, half-way).
  // What is ahead comes from the occupancy grid, not from single echoes: a cone 25 deg
  // wide puts an echo on its axis up to a metre off the thing that returned it, and only
  // hits seen again, and not crossed by later beams, stand. Cells near the map's walls are
  // the walls (a jamb, a closed door's leaf, a wall seen askew), and the lane is sought
  // only while the robot runs along the corridor, not while it turns into it.
  if (!in.grid) return lane_ = 0.0;
  // Things ahead are grown by the robot's radius and 0.1 m: a person is to be passed with
  // that clearance at least (the coffee run says). No more: the grid already shows a body
  // wider than it is on the robot's side, by the cones' smear (the walker, 0.5 m across, is
  // 0.8-1.1 m in the grid), and with 0.15 m the lane past the walker closed on the side the
  // robot was on, and it crossed in front of him to the other.
  const double half = c.width_m / 2 - 0.075, bound = half - in.radius_m, grow = in.radius_m + 0.10;
  // Running along it means heading within 50 deg of its way, or within 80 while passing
  // something close ahead: sidestepping round the walker standing in the corridor, the
  // robot was often 50 deg off, and with the lane sought only within 50 deg it went back
  // to the centerline, into the walker's path. Turning into the corridor (out of a
  // doorway, round a corner) with nothing close, 50: from 80, the robot swung wide into
  // room5's corridor (Fig. 10's SENSE(Corr-1) no longer came back beside the boxes), and
  // from 90 the coffee run's stalled in doorways.
  const double off = std::abs(wrap_angle(std::atan2(dir.y(), dir.x()) - in.pose.theta_rad));
  const bool was_close = std::exchange(passing_close_, false);  // this cycle's scan sets it again
  if (off > deg_to_rad(kLaneKept_deg) || (!was_close && off > deg_to_rad(kLaneSought_deg))) return lane_ = 0.0;
  std::vector<std::pair<double, double>> body;  // across the corridor, what the bodies seen take
  const double robot_l = n.dot(in.pose.position() - c.point);
  // (Ahead, and alongside: from 0.8 m behind to 3.5 m ahead, and `side` off the centerline.)
  const double side = half - 0.45;
  const Vec2 foot = in.pose.position() - (robot_l * n);  // the robot's foot on the centerline
  if (side >= 0)
    occupied_cells(*in.grid, in.pose.position(), 4.0,
                 {foot - 0.8 * dir - side * n, foot - 0.8 * dir + side * n, foot + 3.5 * dir - side * n, foot + 3.5 * dir + side * n}, [&](const Vec2& p) {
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
    if (l >= robot_l) body.emplace_back(l, l + depth);
    else body.emplace_back(l - depth, l);
    if (s < kCloseAhead_m) passing_close_ = true;
  });
  std::vector<std::pair<double, double>> blocked;
  blocked.reserve(body.size());
  for (const auto& [a, b] : body) blocked.emplace_back(a - grow, b + grow);
  if (const auto span = free_span(std::move(blocked), -bound, bound, lane_, robot_l)) return lane_ = (span->lo + span->hi) / 2;
  // No lane with the clearance wanted: the one with the most there is, half-way between
  // the bodies (or a body and a wall) furthest apart, when the robot fits there at all (a
  // gap of 0.9 m between a smoker and the wall is 0.2 m each side). The echoes are smeared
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
  Vec2 dir{std::cos(axis), std::sin(axis)};
  if (dir.dot(toward_ - in.pose.position()) < 0) axis += std::numbers::pi, dir = -dir;
  const Vec2 n{-dir.y(), dir.x()};
  // The lane: the centerline, or beside it where something stands on it.
  set("lane_offset_m", c ? free_lane(in, *c, dir, n) + n.dot(c->point - in.pose.position()) : 0.0);
  // How far the lane is off the centerline: something stands in the corridor, and the
  // lane passes it.
  set("lane_shift_m", c ? std::abs(lane_) : 0.0);
  set("lane_angle_deg", rad_to_deg(wrap_angle(axis - in.pose.theta_rad)));
  rules_mut().update_predicates();
}

Cross::Cross(const std::string& dir, const ControlSpace& space, std::string door)
    : FuzzyBehavior("CROSS(" + door + ")", load(dir, "cross.rules", space)), door_(std::move(door)) {}

constexpr double kWallBand_m = 0.55;  // CROSS: how far off the descriptor's line a door's wall is sought

void Cross::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  if (!d) {
    set("aim_bearing_deg", 0.0);
    rules_mut().update_predicates();
    return;
  }
  // The crossing direction: the door's normal, pointing away from the side we came from.
  Vec2 n{-std::sin(d->wall_angle_rad), std::cos(d->wall_angle_rad)};
  const double along_now = n.dot(in.pose.position() - d->center);
  if (side_ == 0) side_ = along_now <= 0 ? 1 : -1;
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
  // going back to the descriptor's centre (the map's door, up to 0.3 m off) turned the
  // robot into the jamb.
  if (before < -0.5 || before > 2.5) opening_.reset();
  if (in.grid && before > 0.2 && before < 2.0 && n.dot(Vec2(std::cos(in.pose.theta_rad), std::sin(in.pose.theta_rad))) > std::cos(deg_to_rad(50))) {
    // The wall's line is looked for as far either side of the descriptor's as the map's
    // error and the estimate's together may put it (the side door, 0.23 m off in the map,
    // with the estimate 0.25 m off the other way, was 0.4 m from where the descriptor had
    // it, and no jamb was found where it was sought): the jambs are the cells on the line
    // most of them lie on, near their median depth.
    std::vector<Vec2> cells;  // (along the wall, across it)
    occupied_cells(*in.grid, in.pose.position(), 2.5,
                   {d->center - kWallBand_m * n - 1.2 * u, d->center - kWallBand_m * n + 1.2 * u, d->center + kWallBand_m * n - 1.2 * u,
                    d->center + kWallBand_m * n + 1.2 * u},
                   [&](const Vec2& p) {
      const double depth = n.dot(p - d->center), t = u.dot(p - d->center);
      if (std::abs(depth) <= kWallBand_m && std::abs(t) <= 1.2 && depth > -before) cells.emplace_back(t, depth);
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
      if (const auto span = free_span(std::move(jambs), -1.2, 1.2, 0.0, 0.0); span && std::abs((span->lo + span->hi) / 2) < 0.5)
        opening_ = (span->lo + span->hi) / 2;
  }
  // Turned toward the opening past 50 deg, the jambs are not looked for: the opening stays
  // where it was seen. (Going back to the descriptor's centre there, the robot turned back
  // and forth across 50 deg in front of a door the map had 0.4 m off, and never went
  // through: door_offset.)
  if (opening_) center += u * *opening_;
  const double along = n.dot(in.pose.position() - center);          // < 0 before the door
  const double lateral = u.dot(in.pose.position() - center);
  // Off the axis and still before the door: aim at a point on the axis ahead, half the way
  // to the door and at least 0.35 m on (so that close in, it is not beside or behind the
  // robot: it turned round there, and paced the doorway's front for a minute); on the axis,
  // aim through the opening.
  Vec2 aim = center + 1.0 * n;
  if (along < -0.3 && std::abs(lateral) > 0.12) aim = center + (along + std::max(0.35, 0.5 * -along)) * n;
  set("aim_bearing_deg", bearing_deg(in.pose, aim));
  rules_mut().update_predicates();
}

Sense::Sense(const std::string& dir, const ControlSpace& space, std::string corridor)
    : FuzzyBehavior("SENSE(" + corridor + ")", load(dir, "sense.rules", space)), corridor_(std::move(corridor)) {}

void Sense::update(const BehaviorInputs& in) {
  const CorridorDescriptor* c = in.descriptors->corridor(corridor_);
  set("corridor_distance_m", c ? c->area.distance(in.pose.position()) : 1e3);
  const double skew = c ? std::abs(std::remainder(c->axis_rad - in.pose.theta_rad, std::numbers::pi)) : 0.0;
  set("lane_skew_deg", rad_to_deg(skew));
  rules_mut().update_predicates();
}

Find::Find(const std::string& dir, const ControlSpace& space, std::string door)
    : FuzzyBehavior("FIND(" + door + ")", load(dir, "find.rules", space)), door_(std::move(door)) {}

void Find::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  const Vec2 p = in.pose.position();
  if (!d) {
    set("stretch_distance_m", 1e3), set("wall_distance_m", 1e3);
  } else {
    // Alongside: the distance along the wall beyond the stretch's ends.
    const Vec2 dir = d->span_b - d->span_a;
    const double len = dir.norm();
    const Vec2 u = len > 1e-9 ? Vec2(dir / len) : Vec2(std::cos(d->wall_angle_rad), std::sin(d->wall_angle_rad));
    const double t = u.dot(p - d->span_a);
    set("stretch_distance_m", std::max({0.0, -t, t - len}));
    set("wall_distance_m", std::abs(Vec2(-u.y(), u.x()).dot(p - d->span_a)));
  }
  rules_mut().update_predicates();
}

Vec2 target_point(const Descriptors& d, const std::string& id, const Vec2& fallback) {
  if (const auto* p = d.place(id)) return p->rect.center();
  for (const auto& door : d.doors())
    if (door.id == id) return door.center;
  return fallback;
}

Face::Face(const std::string& dir, const ControlSpace& space, std::string target, Vec2 fallback)
    : FuzzyBehavior("FACE(" + target + ")", load(dir, "face.rules", space)), target_(std::move(target)), fallback_(fallback) {}

void Face::update(const BehaviorInputs& in) {
  set("target_bearing_deg", bearing_deg(in.pose, target_point(*in.descriptors, target_, fallback_)));
  rules_mut().update_predicates();
}

Reach::Reach(const std::string& dir, const ControlSpace& space, std::string place, Vec2 fallback)
    : FuzzyBehavior("REACH(" + place + ")", load(dir, "reach.rules", space)), place_(std::move(place)), fallback_(fallback) {}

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
      // Round what the sonars have found near by, too: the map's desk may be 0.3 m off the
      // real one, and a way round the map's corner passed 0.2 m from the real one.
      std::vector<Vec2> sensed;
      if (in.grid && in.plan_round_sensed) {
        const Vec2 r{kSensedReach_m, kSensedReach_m};
        occupied_cells(*in.grid, here, kSensedReach_m, {here - r, here + r}, [&](const Vec2& q) { sensed.push_back(q); });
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
      planned_for_ = p, since_plan_ = 0;
      // A place is reached where the way ends: beside the spot when the spot itself is
      // not free. With the estimate 0.47 m off, the Desk spot as believed lay against the
      // real desk, and the robot circled it for ten minutes with KEEP-OFF turning it away.
      goal_ = in.descriptors->place(place_) && !way_.empty() ? std::optional<Vec2>(way_.back()) : std::nullopt;
    }
    while (way_.size() > 1 && (way_.front() - here).norm() < 0.35) way_.erase(way_.begin());
    if (!way_.empty()) aim = way_.front();
  } else {
    way_.clear(), planned_for_ = {1e9, 1e9}, goal_.reset();
  }
  // A target behind: turn round the free way, not through the desk beside the robot.
  // Which way is chosen once, when the target first falls behind, and kept until it is
  // in front again (otherwise KEEP-OFF and REACH take turns turning it back and forth).
  double bearing = bearing_deg(in.pose, aim);
  if (std::abs(bearing) < 90) turn_sign_ = 0;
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
  rules_mut().update_predicates();
}

double Reach::here() const { return rules().predicate_values()[static_cast<std::size_t>(rules().predicate("target_here"))]; }

Still::Still(const std::string& dir, const ControlSpace& space) : FuzzyBehavior("STILL", load(dir, "still.rules", space)) {}

}  // namespace edi::behaviors
