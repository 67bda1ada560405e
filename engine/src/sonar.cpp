#include "edi/engine/sonar.hpp"

#include "sonar_scene.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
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
  const Vec2 dir = unit(angle_rad);
  const Vec2 end = origin + range_m * dir;
  NearestHit cb(self);
  physics.RayCast(&cb, {static_cast<float>(origin.x()), static_cast<float>(origin.y())},
                  {static_cast<float>(end.x()), static_cast<float>(end.y())});
  if (!cb.hit) return {};
  return echo_of(dir, range_m, specular_rad, cb.fraction, cb.normal);
}

void fire_sonar_ring(World& w, SonarComp& sonar, b2Body* robot_body, double radius_m,
                     std::vector<edi::SonarReading>& out) {
  const SonarDef& def = sonar.def;
  const int n = sonar.rays_per_cone;
  const std::size_t count = def.transducers.size();
  // Each transducer's mount and its rays' directions in the robot's frame, worked out once:
  // a ring then only turns them by the robot's heading.
  if (sonar.ray_dirs.size() != count * static_cast<std::size_t>(n) || sonar.mounts_radius_m != radius_m) {
    sonar.mounts.clear(), sonar.ray_dirs.clear();
    sonar.mounts_radius_m = radius_m;
    for (const auto& t : def.transducers) {
      sonar.mounts.push_back(radius_m * unit(t.mount_rad));
      for (int k = 0; k < n; ++k) {
        const double a = t.beam_rad + def.cone_rad * (static_cast<double>(k) / (n - 1) - 0.5);
        sonar.ray_dirs.emplace_back(std::cos(a), std::sin(a));
      }
    }
    sonar.cos_specular = std::cos(def.specular_rad);
  }
  SonarScene& scene = w.sonar_scene();
  scene.refresh(w.physics(), w.steps());
  const Vec2 at{robot_body->GetPosition().x, robot_body->GetPosition().y};
  // (Box2D's own sine and cosine of the body's angle, which is a float itself.)
  const double c = robot_body->GetTransform().q.c, s = robot_body->GetTransform().q.s;
  const auto turn = [c, s](const Vec2& v) { return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()); };
  out.clear();
  // (The schema's widest cone, 120 deg, has 25 rays.)
  constexpr int kMaxRays = 64;
  if (n < 2 || n > kMaxRays) throw std::logic_error("fire_sonar_ring: " + std::to_string(n) + " rays per cone");
  std::array<Vec2, kMaxRays> dirs;        // (Eigen's vectors: not zeroed)
  std::array<ConeRayHit, kMaxRays> hits;  // (set by cast_cone)
  const double reach = radius_m + def.range_m;
  const double ring_box[4] = {at.x() - reach, at.y() - reach, at.x() + reach, at.y() + reach};
  scene.begin_ring(ring_box, robot_body);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2& mount = sonar.mounts[i];
    // (Worked out coordinate by coordinate: summing two Eigen temporaries here stored the
    // halves of one and read them back whole, a store-forwarding stall each transducer.)
    const Vec2 origin(at.x() + (c * mount.x() - s * mount.y()), at.y() + (s * mount.x() + c * mount.y()));
    for (int k = 0; k < n; ++k) dirs[static_cast<std::size_t>(k)] = turn(sonar.ray_dirs[i * n + k]);
    scene.cast_cone(origin, dirs.data(), n, def.range_m, robot_body, hits.data());
    // The nearest echo: a ray's nearest surface, if it is not too oblique to send one back.
    double nearest = INFINITY;
    for (int k = 0; k < n; ++k)
      if (const ConeRayHit& h = hits[static_cast<std::size_t>(k)]; h.hit && h.cos_incidence >= sonar.cos_specular)
        nearest = std::min(nearest, h.range_m);
    edi::SonarReading r;
    r.mount_x_m = mount.x();
    r.mount_y_m = mount.y();
    r.angle_rad = def.transducers[i].beam_rad;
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
  scene.end_ring();
}

std::vector<edi::SonarReading> fire_sonar_ring(World& w, SonarComp& sonar, b2Body* robot_body, double radius_m) {
  std::vector<edi::SonarReading> out;
  fire_sonar_ring(w, sonar, robot_body, radius_m, out);
  return out;
}

void sonar_system(World& w) {
  for (std::size_t i = 0; i < w.sonars.size(); ++i) {
    SonarComp& s = w.sonars.at(i);
    if (w.time_s() + 1e-9 < s.next_fire_s) continue;
    s.next_fire_s += 1.0 / s.def.rate_hz;
    const Entity e = w.sonars.owner(i);
    fire_sonar_ring(w, s, w.bodies.get(e).body, w.level().robot.radius_m, s.latest);
    s.pending.insert(s.pending.end(), s.latest.begin(), s.latest.end());
    // Without a mind to read them (tools, tests) keep only the last few rings: past eight,
    // the last four (dropped four at a time, not one ring's worth moved down every ring).
    const std::size_t ring = s.def.transducers.size();
    if (s.pending.size() > 8 * ring) s.pending.erase(s.pending.begin(), s.pending.end() - static_cast<long>(4 * ring));
  }
}

}  // namespace edi::engine
