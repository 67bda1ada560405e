// People: walkers follow their waypoints and yield to the robot; standing people sway.
// Bodies are dynamic and driven toward a desired velocity by a bounded force, so they are
// stopped by walls and can nudge a cart, like people.
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace edi::engine {
namespace {

constexpr double kVelocityTau_s = 0.25;  // how fast a person reaches the speed they want
constexpr double kMaxForce_N = 300.0;
constexpr double kYieldStop_m = 0.45;  // clearance to the robot at which a walker waits
constexpr double kYieldSlow_m = 1.4;   // clearance at which it starts to slow down
constexpr double kYieldCos = 0.35;     // the robot is "in the way" within ~70 deg of ahead
constexpr double kArrive_m = 0.1;
constexpr double kAsideFrom_m = 2.0;     // clearance at which a walker meeting the robot starts to step aside
constexpr double kAside_m = 0.6;         // how far off the line of their path, at most
constexpr double kAsideSpeed_mps = 0.3;  // how fast they step across
constexpr double kGiveUp_s = 5.0;        // how long a walker waits for the robot before it turns back
constexpr double kHeldUp_mps = 0.1;      // slowed for the robot and slower than this, a walker is held up by it
constexpr double kLetPass_s = 3.0;       // how long it then waits where it came from, to let the robot by
constexpr double kRepelSpeed_mps = 0.6;  // how fast a person moves off a robot touching them
constexpr double kRepelRange_m = 0.15;   // the clearance over which that falls off by e

Vec2 walk(World& w, WalkerComp& p, const Vec2& pos, const Vec2& v, const Vec2& robot, double clearance) {
  const double t = w.time_s();
  if (p.finished || t < p.pause_until_s || p.def.path.empty()) return {0, 0};
  const Vec2 from = p.next_waypoint > 0 ? p.def.path[p.next_waypoint - 1] : p.def.at;
  // People do not wait for ever: a walker the robot has held up for 5 s goes back
  // to the waypoint it came from (yielding on the way back as well), waits there a while,
  // and tries again. A robot that waits for a walker waiting for it (in a doorway, at a
  // jamb) otherwise stood with it until the time ran out. Pinned by "people: a walker the
  // robot blocks for long turns back, and comes again once the way is clear".
  if (p.turned_back && (from - pos).norm() < kArrive_m) {
    p.turned_back = false;
    p.pause_until_s = t + kLetPass_s;
    return {0, 0};
  }
  Vec2 to = (p.turned_back ? from : p.def.path[p.next_waypoint]) - pos;
  if (!p.turned_back && to.norm() < kArrive_m) {
    const auto n = p.def.path.size();
    if (p.def.loop) {
      p.next_waypoint = (p.next_waypoint + 1) % n;
    } else if (p.next_waypoint + 1 < n) {
      ++p.next_waypoint;
    } else {
      p.finished = true;
    }
    p.pause_until_s = t + p.def.pause_s;
    return {0, 0};
  }
  const Vec2 dir = to.normalized();
  // Yield: slow down, then wait, while the robot is ahead and close.
  const Vec2 rel = robot - pos;
  const double ahead = rel.norm() > 1e-9 ? rel.normalized().dot(dir) : 1.0;
  p.yield_factor =
      ahead > kYieldCos ? std::clamp((clearance - kYieldStop_m) / (kYieldSlow_m - kYieldStop_m), 0.0, 1.0) : 1.0;
  // Held up: slowed for the robot and (pressed to a wall, or waiting) hardly moving.
  if (p.yield_factor >= 1.0 || v.norm() > kHeldUp_mps) {
    p.waiting_since_s = -1.0;
  } else if (p.waiting_since_s < 0.0) {
    p.waiting_since_s = t;
  } else if (t - p.waiting_since_s > kGiveUp_s) {
    p.waiting_since_s = -1.0;
    p.turned_back = !p.turned_back;
    return {0, 0};
  }
  // Give way, as people in a corridor do: meeting the robot, step aside, away from the
  // side it is on, up to 0.6 m off the line of the path (a wall stops them sooner), and
  // drift back to the line once past. Without it a walker down the middle of a corridor
  // 2 m wide leaves no way past it with 0.1 m to spare, and a robot waiting at the wall is
  // waited for in turn. Pinned by "people: a walker meeting the robot steps aside, away
  // from it, and passes".
  const Vec2 seg = p.def.path[p.next_waypoint] - from;
  const Vec2 u = seg.norm() > 1e-6 ? Vec2(seg.normalized()) : dir;
  const Vec2 n{-u.y(), u.x()};  // the path's left
  Vec2 aside{0, 0};
  if (ahead > kYieldCos && clearance < kAsideFrom_m) {
    const double away = n.dot(rel) >= 0 ? -1.0 : 1.0;
    if (away * n.dot(pos - from) < kAside_m) aside = away * kAsideSpeed_mps * n;
  }
  return dir * (p.def.speed_mps * p.yield_factor) + aside;
}

// Keep clear, as people do of anything closing in on them from any side (the repulsion of
// Helbing's social force model), whether walking, waiting or standing: a walker yields only
// to a robot ahead of it, and one coming out of a doorway beside it was walked into.
// Pinned by "people: a walker keeps clear of a robot closing in on it from the side".
Vec2 keep_clear(const Vec2& pos, const Vec2& robot, double clearance) {
  const Vec2 off = pos - robot;
  if (off.norm() < 1e-9) return {0, 0};
  return Vec2(off.normalized()) * (kRepelSpeed_mps * std::exp(-std::max(clearance, 0.0) / kRepelRange_m));
}

Vec2 sway(const World& w, const WalkerComp& p, const Vec2& pos) {
  if (p.def.sway_m <= 0) return Vec2(p.def.at - pos) / kVelocityTau_s;
  // A figure longer one way than the other, along the person's axis (the wall they stand
  // by, else a seeded one): along the floor's x for everyone, a corridor along y had its
  // people sway across it, into the way, and a level turned a quarter turn was harder than
  // the drawn one. Pinned by "people: a standing person's sway has no preferred direction
  // of the floor".
  const double ph = 2.0 * std::numbers::pi * p.sway_freq_hz * w.time_s() + p.sway_phase_rad;
  const Vec2 local{std::sin(ph), 0.6 * std::sin(1.7 * ph + 1.0)};
  const double c = p.sway_axis.x(), s = p.sway_axis.y();
  const Vec2 target = p.def.at + p.def.sway_m * Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
  return (target - pos) / kVelocityTau_s;
}

}  // namespace

void people_system(World& w) {
  if (w.walkers.size() == 0) return;
  const Vec2 robot = w.robot_position();
  const double robot_r = w.level().robot.radius_m;
  for (std::size_t i = 0; i < w.walkers.size(); ++i) {
    WalkerComp& p = w.walkers.at(i);
    b2Body* body = w.bodies.get(w.walkers.owner(i)).body;
    const Vec2 pos{body->GetPosition().x, body->GetPosition().y};
    const Vec2 v{body->GetLinearVelocity().x, body->GetLinearVelocity().y};
    const double clearance = (robot - pos).norm() - robot_r - p.def.radius_m;
    const Vec2 want = (p.def.path.empty() ? sway(w, p, pos) : walk(w, p, pos, v, robot, clearance)) +
                      keep_clear(pos, robot, clearance);
    Vec2 f = body->GetMass() * (want - v) / kVelocityTau_s;
    if (f.norm() > kMaxForce_N) f *= kMaxForce_N / f.norm();
    body->ApplyForceToCenter({static_cast<float>(f.x()), static_cast<float>(f.y())}, true);
  }
}

}  // namespace edi::engine
