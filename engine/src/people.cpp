// People: walkers follow their waypoints and yield to the robot; standing people sway.
// Bodies are dynamic and driven toward a desired velocity by a bounded force, so they are
// stopped by walls and can nudge a cart, like people. A person with nothing solid within
// reach is stepped here rather than by Box2D's solver, exactly as Box2D would step it (see
// step_free).
#include "edi/engine/world.hpp"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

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
  // (Beyond 20 of its ranges the push is under 1e-8 m/s: none.)
  if (off.norm() < 1e-9 || clearance > 20 * kRepelRange_m) return {0, 0};
  return Vec2(off.normalized()) * (kRepelSpeed_mps * std::exp(-std::max(clearance, 0.0) / kRepelRange_m));
}

// A unit vector turned by the unit vector `by`, and put back on the unit circle (one
// Newton step: rounding does not build up over the turns).
Vec2 turned(const Vec2& v, const Vec2& by) {
  const Vec2 r{v.x() * by.x() - v.y() * by.y(), v.x() * by.y() + v.y() * by.x()};
  return r * (1.5 - 0.5 * r.squaredNorm());
}

// The sway's phases ph and 1.7 ph + 1 at this step, as unit vectors: turned on by one
// step's angle from the step before, else worked out from the time. Two sines a person a
// step had been a tenth of the world's step; the turned phases agree with them to 1e-12
// rad over a day. Pinned by "people: a standing person's sway turns its phase on as the
// sine of the time would".
void advance_sway(const World& w, WalkerComp& p) {
  const std::int64_t k = w.steps();
  if (k == p.sway_step) return;
  if (p.sway_step >= 0 && k == p.sway_step + 1) {
    p.sway_phase = turned(p.sway_phase, p.sway_turn);
    p.sway_phase2 = turned(p.sway_phase2, p.sway_turn2);
  } else {
    const double ph = 2.0 * std::numbers::pi * p.sway_freq_hz * w.time_s() + p.sway_phase_rad;
    const double d = 2.0 * std::numbers::pi * p.sway_freq_hz * kPhysicsDt_s;
    p.sway_phase = {std::cos(ph), std::sin(ph)};
    p.sway_phase2 = {std::cos(1.7 * ph + 1.0), std::sin(1.7 * ph + 1.0)};
    p.sway_turn = {std::cos(d), std::sin(d)};
    p.sway_turn2 = {std::cos(1.7 * d), std::sin(1.7 * d)};
  }
  p.sway_step = k;
}

Vec2 sway(const World& w, WalkerComp& p, const Vec2& pos) {
  if (p.def.sway_m <= 0) return Vec2(p.def.at - pos) / kVelocityTau_s;
  // A figure longer one way than the other, along the person's axis (the wall they stand
  // by, else a seeded one): along the floor's x for everyone, a corridor along y had its
  // people sway across it, into the way, and a level turned a quarter turn was harder than
  // the drawn one. Pinned by "people: a standing person's sway has no preferred direction
  // of the floor".
  advance_sway(w, p);
  const Vec2 local{p.sway_phase.y(), 0.6 * p.sway_phase2.y()};
  const double c = p.sway_axis.x(), s = p.sway_axis.y();
  const Vec2 target = p.def.at + p.def.sway_m * Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
  return (target - pos) / kVelocityTau_s;
}

// Off the solver. Box2D solves every awake body each step, as an island of its own when it
// touches nothing: integration, the broad phase's proxy, the contacts of its fat box. For
// a person touching nothing, all of that comes to Box2D's free step (b2Island::Solve with
// no constraints: v += (h / m) f, then c += h v, in float). So a person with nothing solid
// within reach of this step is taken out of Box2D (its body disabled: no proxy, no island,
// no contacts) and given that same step here; the step something comes within reach, its
// body is back in the solver before Box2D looks for contacts. Within reach: a gap (Box2D's
// own, with its polygons' skin) no wider than both bodies can close in a step and a slack.
// Nothing changes in what happens: a person off the solver is sensed (the sonar's scene
// keeps every moving body), drawn, scored and hashed as before. People never sleep (their
// force wakes them each step anyway), so the free step has no sleep timer to keep. Pinned by
// "people: a person touching nothing steps off the solver exactly as Box2D steps it, and is
// back in it before it touches", "people: a door closing on a person off the solver puts
// them back in it" and "people: in a crowd of more than 64 moving bodies people stay in
// Box2D's solver" (tests/engine/people_test.cpp).
constexpr double kReachSlack_m = 0.01;  // two of Box2D's linear slops: float fuzz, a mover's step's change
constexpr double kLook_m = 1.0;         // how far round a person its static gap is measured
constexpr int kRemeasure_steps = 6;     // a person held on the solver by a wall measures again after this
constexpr std::size_t kMaxMovers = 64;  // with more moving bodies than this, people stay on the solver

// The gap from a circle to the nearest static shape within kLook_m of its centre, as Box2D
// measures it (b2Distance with the shapes' radii: 0 when they overlap).
class StaticGap final : public b2QueryCallback {
public:
  StaticGap(const b2Shape& me, const b2Vec2& at, double look_m) : me_(me), gap_m(look_m - me.m_radius) {
    at_.Set(at, 0.0f);
  }
  bool ReportFixture(b2Fixture* f) override {
    if (f->GetBody()->GetType() != b2_staticBody || f->IsSensor()) return true;
    b2DistanceInput in;
    in.proxyA.Set(&me_, 0);
    in.proxyB.Set(f->GetShape(), 0);
    in.transformA = at_;
    in.transformB = f->GetBody()->GetTransform();
    in.useRadii = true;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    gap_m = std::min(gap_m, static_cast<double>(out.distance));
    return true;
  }

private:
  const b2Shape& me_;
  b2Transform at_;

public:
  double gap_m;
};

// A moving body as a circle round its origin that holds all its shapes, and how far any
// point of it can go in a step.
struct Mover {
  const b2Body* body;
  double x, y, radius_m, step_m;
};

// The radius round a body's origin that holds all its shapes.
double reach_of(const b2Body& body) {
  double r = 0;
  for (const b2Fixture* f = body.GetFixtureList(); f; f = f->GetNext()) {
    const b2Shape* s = f->GetShape();
    if (s->GetType() == b2Shape::e_circle) {
      r = std::max(r, static_cast<double>(static_cast<const b2CircleShape*>(s)->m_p.Length() + s->m_radius));
    } else if (s->GetType() == b2Shape::e_polygon) {
      const auto* poly = static_cast<const b2PolygonShape*>(s);
      for (int k = 0; k < poly->m_count; ++k)
        r = std::max(r, static_cast<double>(poly->m_vertices[k].Length() + s->m_radius));
    } else {
      r = INFINITY;  // (the world makes no other shape: whatever it is, keep people on the solver near it)
    }
  }
  return r;
}

void gather_movers(World& w, std::vector<Mover>& out) {
  out.clear();
  for (BodyComp& b : w.bodies) {
    if (!moves(b.kind)) continue;
    const b2Body* body = b.body;
    if (b.reach_m < 0) b.reach_m = reach_of(*body);  // (its shapes never change)
    const b2Vec2 p = body->GetPosition(), v = body->GetLinearVelocity();
    // (|x| + |y| bounds the speed from above, without a square root.)
    const double speed = std::abs(v.x) + std::abs(v.y) + std::abs(body->GetAngularVelocity()) * b.reach_m;
    out.push_back({body, p.x, p.y, b.reach_m, speed * kPhysicsDt_s});
  }
}

// Whether nothing solid is within reach of the person this step (who will move `step_m`),
// measuring its static gap again when the last measure no longer covers the step.
bool out_of_reach(World& w, WalkerComp& p, b2Body* body, const Vec2& pos, double step_m,
                  const std::vector<Mover>& movers) {
  if (p.gap_epoch != w.static_epoch()) p.static_gap_m = -1.0, p.measure_from_step = 0, p.gap_epoch = w.static_epoch();
  // The last measure covers the step while the person is nearer to where it was taken than
  // the gap less the step and the slack.
  const auto covered = [&] {
    const double room = p.static_gap_m - step_m - kReachSlack_m;
    return p.static_gap_m >= 0 && room > 0 && (pos - p.gap_at).squaredNorm() < room * room;
  };
  if (!covered()) {
    if (w.steps() < p.measure_from_step) return false;
    const b2Vec2 at{static_cast<float>(pos.x()), static_cast<float>(pos.y())};
    StaticGap gap(*body->GetFixtureList()->GetShape(), at, kLook_m);
    const auto look = static_cast<float>(kLook_m);
    w.physics().QueryAABB(&gap, b2AABB{{at.x - look, at.y - look}, {at.x + look, at.y + look}});
    p.static_gap_m = gap.gap_m;
    p.gap_at = pos;
    if (!covered()) {
      p.measure_from_step = w.steps() + kRemeasure_steps;
      return false;
    }
  }
  for (const Mover& m : movers) {
    const double reach = m.radius_m + p.def.radius_m + step_m + m.step_m + kReachSlack_m;
    const double dx = m.x - pos.x(), dy = m.y - pos.y();
    if (m.body != body && dx * dx + dy * dy <= reach * reach) return false;
  }
  return true;
}

// Box2D's step of a free body, in its float arithmetic and order (b2Island::Solve, 2.4.1:
// v += (h * invMass) * force; c += h * v), for a body with its centre at its origin.
void step_free(b2Body* body, const b2Vec2& v_after) {
  const auto h = static_cast<float>(kPhysicsDt_s);
  b2Vec2 c = body->GetPosition();
  c += h * v_after;
  body->SetTransform(c, body->GetAngle());
  body->SetLinearVelocity(v_after);
}

}  // namespace

void people_system(World& w) {
  if (w.walkers.size() == 0) return;
  thread_local std::vector<Mover> movers;
  gather_movers(w, movers);
  const bool may_leave = w.def().people_off_solver && movers.size() <= kMaxMovers;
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
    const b2Vec2 force{static_cast<float>(f.x()), static_cast<float>(f.y())};
    const b2Vec2 v_after =
        body->GetLinearVelocity() + (static_cast<float>(kPhysicsDt_s) * (1.0f / body->GetMass())) * force;
    if (may_leave &&
        out_of_reach(w, p, body, pos, (std::abs(v_after.x) + std::abs(v_after.y)) * kPhysicsDt_s, movers)) {
      if (body->IsEnabled()) body->SetEnabled(false);
      step_free(body, v_after);
    } else {
      if (!body->IsEnabled()) body->SetEnabled(true);
      body->ApplyForceToCenter(force, true);
    }
  }
}

}  // namespace edi::engine
