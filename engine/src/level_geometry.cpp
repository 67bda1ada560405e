#include "edi/engine/level_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace edi::engine {

std::vector<std::pair<Vec2, Vec2>> wall_segments(const WallDef& wall) {
  std::vector<std::pair<Vec2, Vec2>> out;
  for (std::size_t i = 0; i + 1 < wall.points.size(); ++i) out.emplace_back(wall.points[i], wall.points[i + 1]);
  if (wall.closed && wall.points.size() > 2) out.emplace_back(wall.points.back(), wall.points.front());
  return out;
}

std::vector<WallPiece> cut_walls(const Level& level, const std::function<bool(const DoorDef&)>& cut) {
  std::vector<WallPiece> out;
  for (std::size_t w = 0; w < level.walls.size(); ++w) {
    const WallDef& wall = level.walls[w];
    const auto segs = wall_segments(wall);
    for (std::size_t s = 0; s < segs.size(); ++s) {
      const Vec2 a = segs[s].first, b = segs[s].second;
      const double len = (b - a).norm();
      if (len <= 1e-9) continue;
      const Vec2 dir = (b - a) / len;
      // Intervals along the segment, in meters from a, that doors remove.
      std::vector<std::pair<double, double>> gaps;
      for (const auto& d : level.doors) {
        if (d.wall_index != static_cast<int>(w) || d.segment_index != static_cast<int>(s) || !cut(d)) continue;
        const double t = (d.at - a).dot(dir);
        gaps.emplace_back(t - d.width_m / 2, t + d.width_m / 2);
      }
      std::sort(gaps.begin(), gaps.end());
      // A segment end is a corner (to be lengthened) unless it is a free end of an open polyline.
      const bool corner_a = wall.closed || s > 0;
      const bool corner_b = wall.closed || s + 1 < segs.size();
      const double half = wall.thickness_m / 2;
      double start = corner_a ? -half : 0.0;
      auto emit = [&](double t0, double t1) {
        if (t1 - t0 > 1e-6) out.push_back({a + t0 * dir, a + t1 * dir, wall.thickness_m});
      };
      for (const auto& g : gaps) {
        emit(start, std::max(start, g.first));
        start = std::max(start, g.second);
      }
      emit(start, corner_b ? len + half : len);
    }
  }
  return out;
}

double distance_to_piece(const Vec2& p, const WallPiece& piece) {
  const Vec2 c = (piece.a + piece.b) / 2;
  const Vec2 d = piece.b - piece.a;
  return distance_to_box(p, c, {d.norm(), piece.thickness_m}, std::atan2(d.y(), d.x()));
}

double distance_to_box(const Vec2& p, const Vec2& center, const Vec2& size, double angle_rad) {
  const Vec2 local = rotate(p - center, -angle_rad);
  const double dx = std::max(std::abs(local.x()) - size.x() / 2, 0.0);
  const double dy = std::max(std::abs(local.y()) - size.y() / 2, 0.0);
  return std::hypot(dx, dy);
}

WallPiece door_leaf(const DoorDef& door) {
  const Vec2 dir = unit(door.wall_angle_rad);
  return {door.at - dir * (door.width_m / 2), door.at + dir * (door.width_m / 2), door.wall_thickness_m * 0.6};
}

}  // namespace edi::engine
