#include "edi/behaviors/path_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace edi::behaviors {

PathGrid::PathGrid(const PriorMap& map, double radius_m, double cell_m, double furniture_margin_m) : cell_m_(cell_m) {
  nx_ = std::max(1, static_cast<int>(std::ceil(map.size.x() / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil(map.size.y() / cell_m)));
  blocked_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  near_wall_.assign(blocked_.size(), 0);
  const double margin = 0.05;
  grow_m_ = radius_m + margin;
  // Doors the map believes open: the gap is cut through the wall the door is on. The map
  // puts door and wall each a little off on their own, so the cut is centred where the
  // door projects onto its wall (the nearest one of its direction), not at the door.
  struct Cut {
    Vec2 at, along, across;
    double half_along, half_across;
  };
  std::vector<Cut> cuts;
  for (const auto& d : map.doors) {
    if (!d.position_known || d.state != DoorState::open) continue;
    const Vec2 along = unit(d.wall_angle_rad), across = left_normal(along);
    double thickness = 0.15;
    const Vec2 at = door_on_wall(map, d, &thickness);
    cuts.push_back({at, along, across, d.width_m / 2 - radius_m + 0.03, thickness / 2 + radius_m + margin + 0.05});
  }
  for (int k = 0; k < nx_ * ny_; ++k) {
    const Vec2 c = center(k);
    bool b = false;
    for (const auto& w : map.walls) {
      const double d = distance_to_segment(c, w.a, w.b) - w.thickness_m / 2;
      if (d < radius_m + margin) b = true;
      if (d < kNearWall_m) near_wall_[static_cast<std::size_t>(k)] = 1;
    }
    for (const auto& f : map.furniture) {
      if (f.circle) {
        b = b || (c - f.center).norm() < f.radius_m + radius_m + margin + furniture_margin_m;
      } else {
        const Vec2 q = rotate(c - f.center, -f.angle_rad);
        const double dx = std::max(0.0, std::abs(q.x()) - f.size.x() / 2),
                     dy = std::max(0.0, std::abs(q.y()) - f.size.y() / 2);
        b = b || std::hypot(dx, dy) < radius_m + margin + furniture_margin_m;
      }
    }
    for (const auto& cut : cuts) {
      const Vec2 r = c - cut.at;
      if (std::abs(r.dot(cut.along)) < cut.half_along && std::abs(r.dot(cut.across)) < cut.half_across) b = false;
    }
    blocked_[static_cast<std::size_t>(k)] = b ? 1 : 0;
  }
  clearance_field();
}

// Each free cell's distance to the nearest blocked one (two-pass chamfer, 1 and sqrt 2),
// capped at the comfort distance: beyond it the way is as good as open floor.
void PathGrid::clearance_field() {
  const double diag = std::sqrt(2.0) * cell_m_;
  clearance_.assign(blocked_.size(), kComfort_m);
  for (std::size_t k = 0; k < blocked_.size(); ++k)
    if (blocked_[k]) clearance_[k] = 0;
  auto relax = [&](int i, int j, int di, int dj, double step) {
    const int u = i + di, v = j + dj;
    if (u < 0 || v < 0 || u >= nx_ || v >= ny_) return;
    double& c = clearance_[static_cast<std::size_t>(j * nx_ + i)];
    c = std::min(c, clearance_[static_cast<std::size_t>(v * nx_ + u)] + step);
  };
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      relax(i, j, -1, 0, cell_m_), relax(i, j, 0, -1, cell_m_), relax(i, j, -1, -1, diag), relax(i, j, 1, -1, diag);
  for (int j = ny_ - 1; j >= 0; --j)
    for (int i = nx_ - 1; i >= 0; --i)
      relax(i, j, 1, 0, cell_m_), relax(i, j, 0, 1, cell_m_), relax(i, j, 1, 1, diag), relax(i, j, -1, 1, diag);
}

double PathGrid::clearance(const Vec2& p) const { return clearance_[static_cast<std::size_t>(cell(p))]; }

int PathGrid::cell(const Vec2& p) const {
  const int i = std::clamp(static_cast<int>(p.x() / cell_m_), 0, nx_ - 1),
            j = std::clamp(static_cast<int>(p.y() / cell_m_), 0, ny_ - 1);
  return j * nx_ + i;
}
Vec2 PathGrid::center(int k) const { return {(k % nx_ + 0.5) * cell_m_, (k / nx_ + 0.5) * cell_m_}; }
bool PathGrid::free(const Vec2& p) const { return !blocked_[static_cast<std::size_t>(cell(p))]; }

int PathGrid::nearest_free(int k, const std::vector<char>& blocked) const {
  if (!blocked[static_cast<std::size_t>(k)]) return k;
  // Rings outwards, up to half a metre: a target beside a counter is reached from beside it.
  const int i0 = k % nx_, j0 = k / nx_, reach = static_cast<int>(std::ceil(0.5 / cell_m_));
  int best = -1;
  double bd = 1e18;
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || blocked[static_cast<std::size_t>(j * nx_ + i)]) continue;
      const double d = di * di + dj * dj;
      if (d < bd) {
        bd = d;
        best = j * nx_ + i;
      }
    }
  return best;
}

bool PathGrid::clear(const Vec2& a, const Vec2& b, double min_clearance_m) const {
  return clear(a, b, min_clearance_m, blocked_);
}

bool PathGrid::clear(const Vec2& a, const Vec2& b, double min_clearance_m, const std::vector<char>& blocked) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (cell_m_ / 2))));
  for (int s = 0; s <= n; ++s) {
    const Vec2 q = a + (b - a) * (static_cast<double>(s) / n);
    if (blocked[static_cast<std::size_t>(cell(q))] || clearance(q) < min_clearance_m) return false;
  }
  return true;
}

std::vector<Vec2> PathGrid::path(const Vec2& from, const Vec2& to) const { return search(from, to, blocked_); }

std::vector<Vec2> PathGrid::path(const Vec2& from, const Vec2& to, const std::vector<Vec2>& sensed) const {
  std::vector<char> blocked = blocked_;
  const int reach = static_cast<int>(std::ceil(grow_m_ / cell_m_));
  for (const Vec2& p : sensed) {
    if (p.x() < 0 || p.y() < 0 || near_wall_[static_cast<std::size_t>(cell(p))]) continue;
    const int i0 = static_cast<int>(p.x() / cell_m_), j0 = static_cast<int>(p.y() / cell_m_);
    for (int j = std::max(0, j0 - reach); j <= std::min(ny_ - 1, j0 + reach); ++j)
      for (int i = std::max(0, i0 - reach); i <= std::min(nx_ - 1, i0 + reach); ++i)
        if ((center(j * nx_ + i) - p).norm() < grow_m_) blocked[static_cast<std::size_t>(j * nx_ + i)] = 1;
  }
  return search(from, to, blocked);
}

std::vector<Vec2> PathGrid::search(const Vec2& from, const Vec2& to, const std::vector<char>& blocked) const {
  const int s = nearest_free(cell(from), blocked), g = nearest_free(cell(to), blocked);
  if (s < 0 || g < 0) return {};
  const std::size_t n = blocked.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto h = [&](int k) {
    const double dx = std::abs(k % nx_ - g % nx_), dy = std::abs(k / nx_ - g / nx_);
    return std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy);
  };
  cost[static_cast<std::size_t>(s)] = 0;
  open.push({h(s), s});
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    if (k == g) break;
    if (f - h(k) > cost[static_cast<std::size_t>(k)] + 1e-9) continue;
    const int i = k % nx_, j = k / nx_;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (!di && !dj) continue;
        const int u = i + di, v = j + dj;
        if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
        const int q = v * nx_ + u;
        if (blocked[static_cast<std::size_t>(q)]) continue;
        if (di && dj &&
            (blocked[static_cast<std::size_t>(j * nx_ + u)] || blocked[static_cast<std::size_t>(v * nx_ + i)]))
          continue;  // no corner cutting
        // A step near what the map knows costs more, up to three times at the inflated edge:
        // the way keeps to the middle of a gap when there is room, and squeezes when not.
        const double near = 1.0 - clearance_[static_cast<std::size_t>(q)] / kComfort_m;
        const double c = cost[static_cast<std::size_t>(k)] + ((di && dj) ? std::sqrt(2.0) : 1.0) * (1.0 + 2.0 * near);
        if (c < cost[static_cast<std::size_t>(q)])
          cost[static_cast<std::size_t>(q)] = c, prev[static_cast<std::size_t>(q)] = k, open.push({c + h(q), q});
      }
  }
  if (!std::isfinite(cost[static_cast<std::size_t>(g)])) return {};
  std::vector<Vec2> cells;
  for (int k = g; k != s; k = prev[static_cast<std::size_t>(k)]) cells.push_back(center(k));
  std::reverse(cells.begin(), cells.end());
  if (cells.empty()) return {blocked[static_cast<std::size_t>(cell(to))] ? center(g) : to};
  // The visible corners: from each, the farthest cell in sight through floor no tighter
  // than the way itself passes there (a shortcut must not shave the desk the way avoided).
  std::vector<Vec2> corners;
  Vec2 at = from;
  std::size_t i = 0;
  while (i < cells.size()) {
    std::size_t far = i;
    double tightest = kComfort_m;
    for (std::size_t k = i; k < cells.size(); ++k) {
      tightest = std::min(tightest, clearance(cells[k]));
      if (clear(at, cells[k], std::min(tightest, clearance(at)) - cell_m_, blocked)) far = k;
    }
    at = cells[far];
    corners.push_back(at);
    i = far + 1;
  }
  // The target itself, or, where it is not free (the robot cannot stand there), the free
  // cell nearest to it: a spot the sonars find against the desk is reached from beside it.
  corners.back() = blocked[static_cast<std::size_t>(cell(to))] ? center(g) : to;
  return corners;
}

}  // namespace edi::behaviors
