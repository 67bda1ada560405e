// The triangular variant of the fuzzy location: X, Y and Θ each a triangle, intersected
// with each percept's triangles (the paper's simpler representation; LocalizationDef::kind).
#include "edi/behaviors/localization.hpp"

#include "localization_shapes.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {

using detail::heading_fit;
using detail::kPi;

double TriangularLocation::Tri::mu(double v) const {
  if (v < c) return l <= 0 ? (v == c ? 1.0 : 0.0) : std::max(0.0, 1.0 - (c - v) / l);
  return r <= 0 ? (v == c ? 1.0 : 0.0) : std::max(0.0, 1.0 - (v - c) / r);
}

double TriangularLocation::intersect(Tri& h, const Tri& lz) {
  const double lo = std::max(h.c - h.l, lz.c - lz.l), hi = std::min(h.c + h.r, lz.c + lz.r);
  if (hi <= lo) return 0.0;
  // The peak of min(h, l): where the inner slopes cross (or the narrower peak, if inside).
  const Tri& left = h.c <= lz.c ? h : lz;
  const Tri& right = h.c <= lz.c ? lz : h;
  double x = left.c;
  if (right.c > left.c) x = (left.c * right.l + right.c * left.r) / std::max(1e-12, left.r + right.l);
  x = std::clamp(x, lo, hi);
  const double height = std::min(h.mu(x), lz.mu(x));
  h.c = x;
  h.l = std::max(1e-3, x - lo);
  h.r = std::max(1e-3, hi - x);
  return height;
}

TriangularLocation::TriangularLocation(const ApproximateMap& map, const Belief& belief, const LocalizationDef& def)
    : map_(map), def_(def) {
  const double small = 0.05, small_th = deg_to_rad(2.0);
  double ex = small, ey = small, et = small_th;
  Pose2 p = belief.pose;
  if (belief.kind == Belief::Kind::uncertain) {
    ex = std::max(small, belief.sigma_x_m);
    ey = std::max(small, belief.sigma_y_m);
    et = std::max(small_th, belief.sigma_theta_rad);
  }
  if (belief.kind == Belief::Kind::ignorance) {
    p = {map.size.x() / 2, map.size.y() / 2, 0.0};
    ex = map.size.x();
    ey = map.size.y();
    et = kPi;
  }
  x_ = {p.x_m, ex, ex};
  y_ = {p.y_m, ey, ey};
  heading_ = {p.theta_rad, et, et};
}

void TriangularLocation::predict(const OdometryIncrement& inc) {
  const double d = std::hypot(inc.dx_m, inc.dy_m);
  const Vec2 w = rotate({inc.dx_m, inc.dy_m}, heading_.c + inc.dtheta_rad / 2);
  x_.c += w.x();
  y_.c += w.y();
  heading_.c = wrap_angle(heading_.c + inc.dtheta_rad);
  // Widening: a share of the distance, plus what the heading's uncertainty sweeps.
  const double grow = d * def_.growth + d * std::sin(std::min(kPi / 2, (heading_.l + heading_.r) / 4));
  x_.l += grow;
  x_.r += grow;
  y_.l += grow;
  y_.r += grow;
  const double tgrow = def_.heading_widen_per_rad * std::abs(inc.dtheta_rad) + def_.heading_widen_per_m * d;
  heading_.l = std::min(kPi, heading_.l + tgrow);
  heading_.r = std::min(kPi, heading_.r + tgrow);
}

void TriangularLocation::observe(const Percepts& percepts) {
  const double core = map_.uncertainty_m + 0.1;
  const double axis_tol = deg_to_rad(20.0);
  for (const auto& w : percepts.walls) {
    if (detail::surface_length(w, def_.sonar_cone_rad) < def_.min_wall_m) continue;
    // The projections can only take walls along X or Y: such a wall constrains one axis.
    double best = 0.3;
    Tri bx{}, by{}, bt{};
    bool on_x = false, found = false;
    for (const auto& mw : map_.walls) {
      const bool horizontal = std::abs(std::sin(mw.angle_rad)) < std::sin(axis_tol);
      const bool vertical = std::abs(std::cos(mw.angle_rad)) < std::sin(axis_tol);
      if (!horizontal && !vertical) continue;
      const Vec2 dir = unit(mw.angle_rad), n = left_normal(dir);
      for (int k = 0; k < 2; ++k) {
        const double theta = wrap_angle(mw.angle_rad - w.angle_rad + k * kPi);
        const double mt = heading_fit(wrap_angle(theta - heading_.c),
                                      (heading_.l + heading_.r) / 2 + def_.theta_core_rad, def_.theta_support_rad);
        if (mt <= 0) continue;
        const double target = (n.dot(mw.a) - (k == 0 ? 1.0 : -1.0) * w.rho_m);
        // n is (0, +-1) for a horizontal wall: the line fixes y; (+-1, 0): x.
        const double v = horizontal ? target / n.y() : target / n.x();
        Tri lv{v, core, core};
        const Tri& h = horizontal ? y_ : x_;
        const double m = std::min(mt, std::max(h.mu(v), lv.mu(h.c)));
        // Along the wall, the percept must overlap it.
        const double along = horizontal ? x_.c : y_.c;
        const double t0 = std::min(horizontal ? mw.a.x() : mw.a.y(), horizontal ? mw.b.x() : mw.b.y()) - 0.5;
        const double t1 = std::max(horizontal ? mw.a.x() : mw.a.y(), horizontal ? mw.b.x() : mw.b.y()) + 0.5;
        if (along < t0 - (horizontal ? x_.l : y_.l) || along > t1 + (horizontal ? x_.r : y_.r)) continue;
        if (m > best) {
          best = m;
          found = true;
          on_x = !horizontal;
          (on_x ? bx : by) = lv;
          bt = {theta, def_.theta_core_rad, def_.theta_core_rad};
        }
      }
    }
    if (!found) continue;  // the faithful variant keeps only the best match: no ambiguity
    Tri lt = bt;
    lt.c = heading_.c + wrap_angle(bt.c - heading_.c);
    intersect(heading_, lt);
    heading_.c = wrap_angle(heading_.c);
    reliability_ = 0.8 * reliability_ + 0.2 * (on_x ? intersect(x_, bx) : intersect(y_, by));
  }
  for (const auto& p : percepts.doors) {
    double best = 0.3;
    Vec2 br{0, 0};
    for (const auto& d : map_.doors)
      for (int k = 0; k < 2; ++k) {
        const double theta = wrap_angle(d.wall_angle_rad - p.wall_angle_rad + k * kPi);
        if (std::abs(wrap_angle(theta - heading_.c)) > (heading_.l + heading_.r) / 2 + def_.theta_core_rad) continue;
        const Vec2 r = d.at - rotate(p.center, theta);
        const double m = std::min(x_.mu(r.x()), y_.mu(r.y()));
        if (m > best) {
          best = m;
          br = r;
        }
      }
    if (best <= 0.3) continue;
    const double c = map_.uncertainty_m + 0.25;
    intersect(x_, {br.x(), c, c});
    intersect(y_, {br.y(), c, c});
  }
}

LocationEstimate TriangularLocation::estimate() const {
  LocationEstimate e;
  e.pose = {x_.c, y_.c, heading_.c};
  // The 0.8-cut of a triangle is a fifth of its support.
  e.half_x_m = 0.2 * (x_.l + x_.r) / 2;
  e.half_y_m = 0.2 * (y_.l + y_.r) / 2;
  e.half_theta_rad = 0.2 * (heading_.l + heading_.r) / 2;
  e.reliability = reliability_;
  e.vacuous = heading_.l >= kPi && x_.l >= map_.size.x();
  return e;
}

Vec2 TriangularLocation::nearest_core(const Vec2& p) const {
  // The 0.8-cut of each projection is its peak plus a fifth of each spread.
  auto clamp = [](double v, const Tri& t) { return std::clamp(v, t.c - 0.2 * t.l, t.c + 0.2 * t.r); };
  return {clamp(p.x(), x_), clamp(p.y(), y_)};
}

double TriangularLocation::membership(const Pose2& p) const {
  Tri t = heading_;
  const double a = heading_.c + wrap_angle(p.theta_rad - heading_.c);
  return std::min({x_.mu(p.x_m), y_.mu(p.y_m), t.mu(a)});
}

}  // namespace edi::behaviors
