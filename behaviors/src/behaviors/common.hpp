#pragma once
// What several behaviors compute alike: their rule file, the bearing of a point, the
// occupied cells of the grid about a region, and the free stretches between spans.

#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace edi::behaviors::detail {

/// The rule file `file` of the rules directory, parsed over `space`.
[[nodiscard]] RuleSet load(const std::string& dir, const char* file, const ControlSpace& space);

/// The bearing of `p` from the robot, in degrees, left positive.
[[nodiscard]] double bearing_deg(const Pose2& pose, const Vec2& p);

// Occupied cells of the occupancy grid within `reach_m` of the robot, each with a neighbour
// (a cell alone is a stray echo: a person, a cart or a jamb fills a few), calling
// `f(point)` for each. Only cells about the corners `region` are looked at: the caller's
// `f` takes nothing outside them (a cell's margin is kept for rounding).
template <class F>
void occupied_cells(const OccupancyGrid& grid, const Vec2& around, double reach_m, std::initializer_list<Vec2> region,
                    F f) {
  const auto& g = grid.def();
  const Vec2 o = grid.origin();
  const auto at = [&](int i, int j) { return grid.cells()[static_cast<std::size_t>(j) * g.cells + i]; };
  const int reach = static_cast<int>(std::ceil(reach_m / g.cell_m));
  const auto cell_of = [&](double x, double from) { return static_cast<int>(std::floor((x - from) / g.cell_m)); };
  const int ci = cell_of(around.x(), o.x()), cj = cell_of(around.y(), o.y());
  int i0 = std::max(0, ci - reach), i1 = std::min(g.cells - 1, ci + reach), j0 = std::max(0, cj - reach),
      j1 = std::min(g.cells - 1, cj + reach);
  Vec2 lo = *region.begin(), hi = lo;
  for (const Vec2& c : region) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  i0 = std::max(i0, cell_of(lo.x(), o.x()) - 1);
  i1 = std::min(i1, cell_of(hi.x(), o.x()) + 1);
  j0 = std::max(j0, cell_of(lo.y(), o.y()) - 1);
  j1 = std::min(j1, cell_of(hi.y(), o.y()) + 1);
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
[[nodiscard]] std::vector<Span> free_gaps(std::vector<std::pair<double, double>> taken, double lo, double hi);

// The free stretch of [lo, hi] between the blocked spans: the one holding `keep`, else the
// nearest to `near`, a wider one rather than a narrower (up to a metre); nothing when none
// is left.
[[nodiscard]] std::optional<Span> free_span(std::vector<std::pair<double, double>> blocked, double lo, double hi,
                                            double keep, double near);

// The widest stretch of [lo, hi] between the `taken` spans, the first of equals; nothing
// when they cover it.
[[nodiscard]] std::optional<Span> widest_gap(std::vector<std::pair<double, double>> taken, double lo, double hi);

}  // namespace edi::behaviors::detail
