// Dead reckoning on the grid location H (paper §5, Fig. 12): H shifted by the odometry
// increment, cell by cell by each cell's own heading while headings differ, and widened by
// what the motion may have been off. The matching and fusion of percepts are in
// localization.cpp.
#include "edi/behaviors/localization.hpp"

#include "localization_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace edi::behaviors {

using detail::kPi;

void GridLocation::shift(int di, int dj) {
  if (di == 0 && dj == 0) return;
  // Move the active box's contents; what it leaves behind falls to the bias.
  const Box from = act_;
  std::vector<float> h, th, tw, rx, ry;
  for (int j = from.j0; j <= from.j1; ++j)
    for (int i = from.i0; i <= from.i1; ++i) {
      const std::size_t q = idx(i, j);
      h.push_back(height_[q]), th.push_back(heading_[q]), tw.push_back(heading_width_[q]), rx.push_back(rx_[q]),
          ry.push_back(ry_[q]);
      height_[q] = static_cast<float>(def_.bias);
      rx_[q] = ry_[q] = 0.0f;
    }
  Box to{nx_, -1, ny_, -1};
  std::size_t k = 0;
  for (int j = from.j0; j <= from.j1; ++j)
    for (int i = from.i0; i <= from.i1; ++i, ++k) {
      const int u = i + di, v = j + dj;
      if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
      const std::size_t q = idx(u, v);
      height_[q] = h[k];
      heading_[q] = th[k];
      heading_width_[q] = tw[k];
      rx_[q] = rx[k];
      ry_[q] = ry[k];
      to.i0 = std::min(to.i0, u);
      to.i1 = std::max(to.i1, u);
      to.j0 = std::min(to.j0, v);
      to.j1 = std::max(to.j1, v);
    }
  if (to.i1 < 0) {
    // All of H was carried off the grid: nowhere it allows is on the floor.
    set_vacuous();
    estimate_.reliability = 0;
    return;
  }
  act_ = to;
}

void GridLocation::dilate(float w) {
  // Max-product with a 3x3 kernel: a cell becomes possible if a neighbour was, a little less.
  const Box b = grown(act_, 1);
  std::vector<float> src;
  src.reserve(static_cast<std::size_t>(b.width()) * static_cast<std::size_t>(b.height()));
  for (int j = b.j0; j <= b.j1; ++j)
    for (int i = b.i0; i <= b.i1; ++i) src.push_back(height_[idx(i, j)]);
  auto at = [&](int i, int j) {
    return src[static_cast<std::size_t>(j - b.j0) * static_cast<std::size_t>(b.width()) +
               static_cast<std::size_t>(i - b.i0)];
  };
  for (int j = b.j0; j <= b.j1; ++j)
    for (int i = b.i0; i <= b.i1; ++i) {
      float best = at(i, j);
      int fi = i, fj = j;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int u = i + di, v = j + dj;
          if ((di == 0 && dj == 0) || !b.contains(u, v)) continue;
          const float val = at(u, v) * w;
          if (val > best) {
            best = val;
            fi = u;
            fj = v;
          }
        }
      if (fi != i || fj != j) {
        height_[idx(i, j)] = best, heading_[idx(i, j)] = heading_[idx(fi, fj)],
                       heading_width_[idx(i, j)] = heading_width_[idx(fi, fj)];
        rx_[idx(i, j)] = ry_[idx(i, j)] = 0.0f;  // possible through a neighbour: anywhere in it
      }
    }
  act_ = b;
}

void GridLocation::apply_motion() {
  // Each cell moves by the pending motion turned to its own heading; a cell whose heading
  // is unknown (core over 90 deg) stays, its neighbours being as possible (dilation).
  const Box from = act_;
  std::vector<float> h, th, tw, off, rx, ry;
  std::vector<int> ti, tj;
  for (int j = from.j0; j <= from.j1; ++j)
    for (int i = from.i0; i <= from.i1; ++i) {
      const std::size_t q = idx(i, j);
      // From where in the cell the pose has got to: a motion of less than a cell, rounded
      // to whole cells each time, would be lost (across the grid's axes) or doubled (along
      // them). Pinned by "localization: headings apart, each cell moves its own way at the
      // speed driven".
      Vec2 c = cell_center(i, j) + Vec2(rx_[q], ry_[q]);
      if (heading_width_[q] <= kPi / 2) c += rotate({pending_.x_m, pending_.y_m}, heading_[q]);
      const int u = static_cast<int>(std::floor((c.x() - origin_.x()) / def_.cell_m)),
                v = static_cast<int>(std::floor((c.y() - origin_.y()) / def_.cell_m));
      const Vec2 rest = c - cell_center(u, v);
      h.push_back(height_[q]), th.push_back(static_cast<float>(wrap_angle(heading_[q] + pending_.theta_rad))),
          tw.push_back(heading_width_[q]), ti.push_back(u), tj.push_back(v);
      rx.push_back(static_cast<float>(rest.x()));
      ry.push_back(static_cast<float>(rest.y()));
      off.push_back(static_cast<float>(rest.norm()));
      height_[q] = static_cast<float>(def_.bias);
      rx_[q] = ry_[q] = 0.0f;
    }
  // Of two cells as possible that land in one, the one that lands nearer its middle is
  // kept, never the first in the scan's order: that would favour one direction of the floor
  // (a mirrored floor is scanned the other way round). Pinned by "levels: localize_ignorance
  // mirrored and turned is localized as often as drawn".
  std::vector<float> landed(height_.size(), INFINITY);
  Box to{nx_, -1, ny_, -1};
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (ti[k] < 0 || tj[k] < 0 || ti[k] >= nx_ || tj[k] >= ny_) continue;
    const std::size_t q = idx(ti[k], tj[k]);
    if (h[k] < height_[q] || (h[k] == height_[q] && !(off[k] < landed[q]))) continue;
    landed[q] = off[k];
    rx_[q] = rx[k];
    ry_[q] = ry[k];
    height_[q] = h[k];
    heading_[q] = th[k];
    heading_width_[q] = tw[k];
    to.i0 = std::min(to.i0, ti[k]);
    to.i1 = std::max(to.i1, ti[k]);
    to.j0 = std::min(to.j0, tj[k]);
    to.j1 = std::max(to.j1, tj[k]);
  }
  act_ = to.i1 < 0 ? Box{0, 0, 0, 0} : to;
  pending_ = {};
  recompute_box();
}

void GridLocation::predict(const OdometryIncrement& inc) {
  const double d = std::hypot(inc.dx_m, inc.dy_m);
  if (one_heading() && estimate_.half_theta_rad <= deg_to_rad(20)) {
    // One heading for all: shift the whole of H, keeping the part of a cell not yet moved.
    if (pending_.x_m != 0 || pending_.y_m != 0 || pending_.theta_rad != 0) apply_motion();
    carry_ += rotate({inc.dx_m, inc.dy_m}, estimate_.pose.theta_rad + inc.dtheta_rad / 2);
    const int di = static_cast<int>(std::trunc(carry_.x() / def_.cell_m)),
              dj = static_cast<int>(std::trunc(carry_.y() / def_.cell_m));
    carry_ -= Vec2(di, dj) * def_.cell_m;
    shift(di, dj);
    if (di != 0 || dj != 0) recompute_box();  // off the floor, nothing is possible
    for (int j = act_.j0; j <= act_.j1; ++j)
      for (int i = act_.i0; i <= act_.i1; ++i)
        heading_[idx(i, j)] = static_cast<float>(wrap_angle(heading_[idx(i, j)] + inc.dtheta_rad));
  } else {
    // Headings differ from cell to cell (from ignorance): each cell moves its own way, in
    // steps of half a cell.
    pending_ = compose(pending_, {inc.dx_m, inc.dy_m, inc.dtheta_rad});
    if (std::hypot(pending_.x_m, pending_.y_m) >= def_.cell_m / 2 || std::abs(pending_.theta_rad) >= deg_to_rad(5))
      apply_motion();
  }
  travel_m_ += d;
  const float widen =
      static_cast<float>(def_.heading_widen_per_rad * std::abs(inc.dtheta_rad) + def_.heading_widen_per_m * d);
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i)
      heading_width_[idx(i, j)] = std::min(static_cast<float>(kPi), heading_width_[idx(i, j)] + widen);
  // A cell of widening per cell / growth travelled (from ignorance: whatever it was, it
  // stays possible).
  const float w = estimate_.vacuous ? 1.0f : static_cast<float>(def_.dilation);
  const double step = estimate_.vacuous ? def_.cell_m : def_.cell_m / def_.growth;
  bool dilated = false;
  while (travel_m_ >= step) {
    dilate(w);
    travel_m_ -= step;
    dilated = true;
  }
  if (dilated) recompute_box();
  update_estimate();
}

}  // namespace edi::behaviors
