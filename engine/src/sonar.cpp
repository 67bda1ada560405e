#include "edi/engine/sonar.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace edi::engine {
namespace {

class NearestHit final : public b2RayCastCallback {
public:
  explicit NearestHit(const b2Body* self) : self_(self) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& p, const b2Vec2& n, float f) override {
    if (fixture->GetBody() == self_ || fixture->IsSensor()) return -1.0f;  // ignore, keep going
    hit = true;
    point = p;
    normal = n;
    fraction = f;
    return f;  // clip the ray here: later reports can only be nearer
  }
  bool hit = false;
  b2Vec2 point{0, 0}, normal{0, 0};
  float fraction = 1.0f;

private:
  const b2Body* self_;
};

// The echo of a ray that met a surface with `normal` at `fraction` of its length.
RayEcho echo_of(const Vec2& dir, double range_m, double specular_rad, float fraction, const b2Vec2& normal) {
  RayEcho r;
  r.hit = true;
  r.range_m = fraction * range_m;
  const double cos_inc = std::clamp(-(dir.x() * normal.x + dir.y() * normal.y), -1.0, 1.0);
  r.incidence_rad = std::acos(cos_inc);
  r.echo = r.incidence_rad <= specular_rad;
  return r;
}

}  // namespace

RayEcho cast_sonar_ray(const b2World& physics, const Vec2& origin, double angle_rad, double range_m,
                       double specular_rad, const b2Body* self) {
  const Vec2 dir{std::cos(angle_rad), std::sin(angle_rad)};
  const Vec2 end = origin + range_m * dir;
  NearestHit cb(self);
  physics.RayCast(&cb, {static_cast<float>(origin.x()), static_cast<float>(origin.y())},
                  {static_cast<float>(end.x()), static_cast<float>(end.y())});
  if (!cb.hit) return {};
  return echo_of(dir, range_m, specular_rad, cb.fraction, cb.normal);
}

namespace {

// The fixtures whose boxes overlap a query box, in the order the broad phase gives them
// (deterministic), each once; the robot itself and sensors (zones) left out.
class Candidates final : public b2QueryCallback {
public:
  explicit Candidates(const b2Body* self) : self_(self) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() != self_ && !fixture->IsSensor() &&
        std::find(found.begin(), found.end(), fixture) == found.end())
      found.push_back(fixture);
    return true;
  }
  std::vector<b2Fixture*> found;
  std::vector<b2Vec2> ends;  // (the rays' ends and directions, kept for the next cone)
  std::vector<Vec2> dirs;

private:
  const b2Body* self_;
};

// The rays of one cone, from `origin` at `angles`: the box round them is asked of the broad
// phase once, and each ray is cast against what is in it, as b2World::RayCast would cast it
// against what its tree walk meets: each shape with the ray clipped at the nearest hit so
// far. Every shape a ray can meet overlaps the box, so the nearest hit is the one
// b2World::RayCast finds (two shapes hit at the very same fraction may give the other's
// normal).
void cast_cone(const b2World& physics, const Vec2& origin, const double* angles, int n, double range_m,
               double specular_rad, RayEcho* out, Candidates& near) {
  const b2Vec2 p1{static_cast<float>(origin.x()), static_cast<float>(origin.y())};
  std::vector<b2Vec2>& ends = near.ends;
  std::vector<Vec2>& dirs = near.dirs;
  ends.resize(static_cast<std::size_t>(n)), dirs.resize(static_cast<std::size_t>(n));
  b2AABB box{p1, p1};
  for (int k = 0; k < n; ++k) {
    dirs[k] = {std::cos(angles[k]), std::sin(angles[k])};
    const Vec2 end = origin + range_m * dirs[k];
    ends[k] = {static_cast<float>(end.x()), static_cast<float>(end.y())};
    box.lowerBound = b2Min(box.lowerBound, ends[k]);
    box.upperBound = b2Max(box.upperBound, ends[k]);
  }
  near.found.clear();
  physics.QueryAABB(&near, box);
  for (int k = 0; k < n; ++k) {
    b2RayCastInput input{p1, ends[k], 1.0f};
    bool hit = false;
    b2Vec2 normal{0, 0};
    for (b2Fixture* f : near.found)
      for (int child = 0; child < f->GetShape()->GetChildCount(); ++child)
        if (b2RayCastOutput o; f->RayCast(&o, input, child)) {
          hit = true;
          input.maxFraction = o.fraction;
          normal = o.normal;
        }
    out[k] = hit ? echo_of(dirs[k], range_m, specular_rad, input.maxFraction, normal) : RayEcho{};
  }
}

}  // namespace

std::vector<behaviors::SonarReading> fire_sonar_ring(World& w, SonarComp& sonar, b2Body* robot_body, double radius_m) {
  const SonarDef& def = sonar.def;
  const Pose2 pose{robot_body->GetPosition().x, robot_body->GetPosition().y, robot_body->GetAngle()};
  std::vector<behaviors::SonarReading> out;
  out.reserve(def.transducers.size());
  const int n = sonar.rays_per_cone;
  std::vector<double> angles(static_cast<std::size_t>(n));
  std::vector<RayEcho> echoes(static_cast<std::size_t>(n));
  Candidates near(robot_body);
  for (const auto& t : def.transducers) {
    const Vec2 mount_local = radius_m * Vec2(std::cos(t.mount_rad), std::sin(t.mount_rad));
    const Vec2 origin = pose.position() + rotate(mount_local, pose.theta_rad);
    double nearest = INFINITY;
    for (int k = 0; k < n; ++k)
      angles[k] = pose.theta_rad + t.beam_rad + def.cone_rad * (static_cast<double>(k) / (n - 1) - 0.5);
    cast_cone(w.physics(), origin, angles.data(), n, def.range_m, def.specular_rad, echoes.data(), near);
    for (int k = 0; k < n; ++k)
      if (echoes[k].echo) nearest = std::min(nearest, echoes[k].range_m);
    behaviors::SonarReading r;
    r.mount_x_m = mount_local.x();
    r.mount_y_m = mount_local.y();
    r.angle_rad = t.beam_rad;
    r.max_range_m = def.range_m;
    r.time_s = w.time_s();
    if (std::isfinite(nearest)) {
      const double noisy = nearest + sonar.rng.normal(0.0, def.noise_m + def.noise_rel * nearest);
      // A reading at or past the maximum would read as "no echo"; keep echoes below it.
      r.range_m = std::clamp(noisy, def.min_range_m, std::nextafter(def.range_m, 0.0));
    } else {
      r.range_m = def.range_m;
    }
    out.push_back(r);
  }
  return out;
}

void sonar_system(World& w) {
  for (std::size_t i = 0; i < w.sonars.size(); ++i) {
    SonarComp& s = w.sonars.at(i);
    if (w.time_s() + 1e-9 < s.next_fire_s) continue;
    s.next_fire_s += 1.0 / s.def.rate_hz;
    const Entity e = w.sonars.owner(i);
    s.latest = fire_sonar_ring(w, s, w.bodies.get(e).body, w.level().robot.radius_m);
    s.pending.insert(s.pending.end(), s.latest.begin(), s.latest.end());
    // Without a mind to read them (tools, tests) keep only the last few rings.
    const std::size_t cap = 8 * s.def.transducers.size();
    if (s.pending.size() > cap) s.pending.erase(s.pending.begin(), s.pending.end() - static_cast<long>(cap));
  }
}

}  // namespace edi::engine
