#include "edi/engine/prior_map.hpp"

#include "edi/engine/level_geometry.hpp"
#include "edi/engine/rng.hpp"

#include <cmath>
#include <numbers>

namespace edi::engine {
namespace {

// A rigid error: rotate about `pivot`, then shift.
struct MapError {
  Vec2 pivot{0, 0};
  Vec2 shift{0, 0};
  double rotate_rad = 0.0;
  [[nodiscard]] Vec2 apply(const Vec2& p) const { return pivot + rotate(p - pivot, rotate_rad) + shift; }
};

MapError error_for(const MapNote& note, const Vec2& pivot, const MapNoiseDef& noise, Rng& rng) {
  MapError e{pivot, note.offset, note.rotate_rad};
  if (noise.position_noise_m > 0)
    e.shift += Vec2{rng.normal(0, noise.position_noise_m), rng.normal(0, noise.position_noise_m)};
  if (noise.heading_noise_rad > 0) e.rotate_rad += rng.normal(0, noise.heading_noise_rad);
  if (noise.max_offset_m > 0) {
    // Uniform in the disc of that radius.
    const double r = noise.max_offset_m * std::sqrt(rng.uniform()), a = rng.uniform(0, 2 * std::numbers::pi);
    e.shift += Vec2{r * std::cos(a), r * std::sin(a)};
  }
  return e;
}

Vec2 centroid(const std::vector<Vec2>& pts) {
  Vec2 c{0, 0};
  for (const auto& p : pts) c += p;
  return pts.empty() ? c : Vec2(c / static_cast<double>(pts.size()));
}

}  // namespace

edi::PriorMap build_prior_map(const Level& level, std::uint64_t seed) {
  Rng rng(seed, "map");
  edi::PriorMap map;
  map.size = level.size;
  for (const auto& w : level.walls) {
    if (!w.map.known) continue;
    const MapError e = error_for(w.map, centroid(w.points), level.map_noise, rng);
    for (const auto& [a, b] : wall_segments(w)) map.walls.push_back({e.apply(a), e.apply(b), w.thickness_m});
  }
  for (const auto& p : level.places) {
    if (!p.map.known) continue;
    const MapError e = error_for(p.map, p.rect.center(), level.map_noise, rng);
    const Vec2 c = e.apply(p.rect.center()), h{p.rect.width() / 2, p.rect.height() / 2};
    map.places.push_back({p.id, p.kind, {c.x() - h.x(), c.y() - h.y(), c.x() + h.x(), c.y() + h.y()}, e.rotate_rad});
  }
  for (const auto& d : level.doors) {
    if (!d.map.known) continue;
    const MapError e = error_for(d.map, d.at, level.map_noise, rng);
    edi::MapDoor m;
    m.id = d.id;
    m.at = e.apply(d.at);
    m.width_m = d.width_m;
    m.wall_angle_rad = wrap_angle(d.wall_angle_rad + e.rotate_rad);
    m.state = d.map.state.value_or(d.state);
    m.position_known = !d.map.position_unknown;
    if (d.wall_index >= 0) {
      const auto seg = wall_segments(level.walls[d.wall_index])[d.segment_index];
      m.wall_a = e.apply(seg.first);
      m.wall_b = e.apply(seg.second);
      // All the map has is the wall: put the door at its segment's middle.
      if (!m.position_known) m.at = e.apply((seg.first + seg.second) / 2);
    } else {
      m.wall_a = m.wall_b = m.at;
    }
    m.connects = d.connects;
    map.doors.push_back(std::move(m));
  }
  for (const auto& f : level.furniture) {
    if (!f.map.known) continue;
    const MapError e = error_for(f.map, f.center, level.map_noise, rng);
    map.furniture.push_back(
        {f.id, f.circle, e.apply(f.center), f.size, f.radius_m, wrap_angle(f.angle_rad + e.rotate_rad)});
  }
  return map;
}

edi::MindSetup build_mind_setup(const Level& level, std::uint64_t seed) {
  edi::MindSetup s;
  s.map = build_prior_map(level, seed);
  s.belief = level.robot.belief;
  // Total ignorance: the mind is not told where the robot starts, not even by accident.
  if (s.belief.kind == edi::Belief::Kind::ignorance) s.belief.pose = {level.size.x() / 2, level.size.y() / 2, 0.0};
  s.body.radius_m = level.robot.radius_m;
  s.body.max_speed_mps = level.robot.max_speed_mps;
  s.body.max_turn_rps = level.robot.max_turn_rps;
  s.body.sonar_cone_rad = level.robot.sonar.cone_rad;
  s.body.sonar_range_m = level.robot.sonar.range_m;
  // As fire_sonar_ring() places them (sonar.cpp): on the rim, at mount_rad.
  for (const auto& t : level.robot.sonar.transducers)
    s.body.sonars.push_back(
        {level.robot.radius_m * std::cos(t.mount_rad), level.robot.radius_m * std::sin(t.mount_rad), t.beam_rad});
  s.task = level.task.spec;
  s.localization = level.robot.localization;
  // The map's declared noise (a position error of that sigma on every feature, and a
  // heading error that moves a feature's far end): what the robot may assume of its map.
  s.localization.map_uncertainty_m = std::max(0.1, 2 * level.map_noise.position_noise_m + level.map_noise.max_offset_m +
                                                       2.0 * std::sin(level.map_noise.heading_noise_rad));
  return s;
}

}  // namespace edi::engine
