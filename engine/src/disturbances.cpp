// Per-seed disturbances: where people stand and walk, where the cart is, how far the wet
// patch spreads. The map's share (features off by up to map_m) is drawn with the map.
#include "edi/engine/level.hpp"
#include "edi/engine/level_geometry.hpp"
#include "edi/engine/rng.hpp"

#include <algorithm>
#include <cmath>

namespace edi::engine {
namespace {

constexpr int kDraws = 20;
constexpr double kMargin_m = 0.05;  // free floor: this much clear of anything

struct Floor {
  const Level& L;
  std::vector<WallPiece> solid;

  explicit Floor(const Level& level) : L(level), solid(cut_walls(level, [](const DoorDef&) { return true; })) {
    for (const auto& d : L.doors)
      if (d.state == DoorState::closed) solid.push_back(door_leaf(d));
  }
  [[nodiscard]] bool on_floor(const Vec2& p, double r) const {
    return p.x() - r >= 0 && p.y() - r >= 0 && p.x() + r <= L.size.x() && p.y() + r <= L.size.y();
  }
  // Clearance of the disc (p, r) from walls, furniture and the robot's start; people and
  // carts other than `self` too when `bodies`.
  [[nodiscard]] double clearance(const Vec2& p, double r, const void* self, bool bodies) const {
    double best = INFINITY;
    for (const auto& w : solid) best = std::min(best, distance_to_piece(p, w) - r);
    for (const auto& f : L.furniture)
      best = std::min(
          best,
          (f.circle ? (p - f.center).norm() - f.radius_m : distance_to_box(p, f.center, f.size, f.angle_rad)) - r);
    best = std::min(best, (p - L.robot.at).norm() - L.robot.radius_m - r);
    if (!bodies) return best;
    for (const auto& q : L.people)
      if (&q != self) best = std::min(best, (p - q.at).norm() - q.radius_m - r);
    for (const auto& c : L.carts)
      if (&c != self) best = std::min(best, distance_to_box(p, c.center, c.size, c.angle_rad) - r);
    return best;
  }
  [[nodiscard]] bool cart_free(const CartDef& c) const {
    for (int k = 0; k < 16; ++k) {
      const double u = (k % 4) / 3.0 - 0.5, v = (k / 4) / 3.0 - 0.5;
      const Vec2 q = c.center + rotate({u * c.size.x(), v * c.size.y()}, c.angle_rad);
      if (!on_floor(q, 0) || clearance(q, 0.0, &c, true) < kMargin_m) return false;
    }
    return true;
  }
};

Vec2 jitter(Rng& rng, double bound) { return {rng.uniform(-bound, bound), rng.uniform(-bound, bound)}; }

}  // namespace

Level disturbed(const Level& level, std::uint64_t seed) {
  const DisturbanceDef& d = level.disturbances;
  if (!d.any()) return level;
  Level L = level;
  Rng rng(seed, "disturbances");
  const Floor floor(L);
  for (auto& p : L.people) {
    const Vec2 was = p.at;
    bool moved = false;
    for (int k = 0; k < kDraws && !moved && d.people_m > 0; ++k) {
      p.at = was + jitter(rng, d.people_m);
      moved = floor.on_floor(p.at, p.radius_m) && floor.clearance(p.at, p.radius_m, &p, true) >= kMargin_m;
    }
    if (!moved) p.at = was;
    // A walker's path is where it walks, not where it starts: each waypoint on free floor,
    // the first one where it now stands if it started there.
    for (std::size_t i = 0; i < p.path.size(); ++i) {
      if (i == 0 && (p.path[0] - was).norm() < 1e-9) {
        p.path[0] = p.at;
        continue;
      }
      const Vec2 w = p.path[i];
      for (int k = 0; k < kDraws && d.people_m > 0; ++k) {
        const Vec2 q = w + jitter(rng, d.people_m);
        if (floor.on_floor(q, p.radius_m) && floor.clearance(q, p.radius_m, &p, false) >= kMargin_m) {
          p.path[i] = q;
          break;
        }
      }
    }
  }
  for (auto& c : L.carts) {
    const Vec2 was = c.center;
    bool moved = false;
    for (int k = 0; k < kDraws && !moved && d.carts_m > 0; ++k) {
      c.center = was + jitter(rng, d.carts_m);
      moved = floor.cart_free(c);
    }
    if (!moved) c.center = was;
  }
  for (auto& z : L.zones) {
    if (d.zones_m <= 0) break;
    Rect r = z.rect;
    r.x0 += rng.uniform(-d.zones_m, d.zones_m);
    r.x1 += rng.uniform(-d.zones_m, d.zones_m);
    r.y0 += rng.uniform(-d.zones_m, d.zones_m);
    r.y1 += rng.uniform(-d.zones_m, d.zones_m);
    r.x0 = std::max(0.0, r.x0);
    r.y0 = std::max(0.0, r.y0);
    r.x1 = std::min(L.size.x(), r.x1);
    r.y1 = std::min(L.size.y(), r.y1);
    if (r.x1 - r.x0 >= 0.2 && r.y1 - r.y0 >= 0.2) z.rect = r;  // never turned inside out
  }
  return L;
}

}  // namespace edi::engine
