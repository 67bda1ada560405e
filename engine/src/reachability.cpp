// Flood fill over a grid of the free floor, obstacles grown by the robot's radius.
#include "edi/engine/level_geometry.hpp"
#include "level_semantics.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace edi::engine {

bool reachable(const Level& level, const Vec2& from, const Rect& target, double radius_m,
               const std::function<bool(const DoorDef&)>& open) {
  const double cell = std::max(0.05, std::max(level.size.x(), level.size.y()) / 1500.0);
  const int nx = static_cast<int>(std::ceil(level.size.x() / cell));
  const int ny = static_cast<int>(std::ceil(level.size.y() / cell));
  std::vector<unsigned char> blocked(static_cast<std::size_t>(nx) * ny, 0);
  const double grow = radius_m * 0.95;  // slack for the grid's own discretisation

  auto mark = [&](double x0, double y0, double x1, double y1, const std::function<double(const Vec2&)>& dist) {
    const int i0 = std::max(0, static_cast<int>(std::floor((x0 - grow) / cell)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::ceil((x1 + grow) / cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((y0 - grow) / cell)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((y1 + grow) / cell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (dist({(i + 0.5) * cell, (j + 0.5) * cell}) < grow) blocked[static_cast<std::size_t>(j) * nx + i] = 1;
  };
  auto mark_piece = [&](const WallPiece& p) {
    const double h = p.thickness_m / 2;
    mark(std::min(p.a.x(), p.b.x()) - h, std::min(p.a.y(), p.b.y()) - h, std::max(p.a.x(), p.b.x()) + h,
         std::max(p.a.y(), p.b.y()) + h, [&](const Vec2& q) { return distance_to_piece(q, p); });
  };
  for (const auto& p : cut_walls(level, open)) mark_piece(p);
  for (const auto& f : level.furniture) {
    const double r = f.circle ? f.radius_m : f.size.norm() / 2;
    mark(f.center.x() - r, f.center.y() - r, f.center.x() + r, f.center.y() + r, [&](const Vec2& q) {
      return f.circle ? std::max(0.0, (q - f.center).norm() - f.radius_m)
                      : distance_to_box(q, f.center, f.size, f.angle_rad);
    });
  }

  auto index = [&](const Vec2& p) -> long {
    const int i = static_cast<int>(p.x() / cell), j = static_cast<int>(p.y() / cell);
    if (i < 0 || j < 0 || i >= nx || j >= ny) return -1;
    return static_cast<long>(j) * nx + i;
  };
  const long start = index(from);
  if (start < 0) return false;
  std::vector<unsigned char> seen(blocked.size(), 0);
  std::deque<long> queue{start};
  seen[start] = 1;
  blocked[start] = 0;  // the start itself is checked separately for overlaps
  while (!queue.empty()) {
    const long c = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
    if (target.contains({(i + 0.5) * cell, (j + 0.5) * cell})) return true;
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      const long n = static_cast<long>(b) * nx + a;
      if (seen[n] || blocked[n]) continue;
      seen[n] = 1;
      queue.push_back(n);
    }
  }
  return false;
}

}  // namespace edi::engine
