#pragma once
// Plain 2D geometry shared by the mind and the world. Units: meters and radians.

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace edi {

using Vec2 = Eigen::Vector2d;

/// A planar pose: position in meters, heading in radians (counter-clockwise from +x).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;

  [[nodiscard]] Vec2 position() const { return {x_m, y_m}; }
};

[[nodiscard]] inline double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
[[nodiscard]] inline double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// Wraps an angle into (-pi, pi].
[[nodiscard]] inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// The unit vector at angle `a` (counter-clockwise from +x).
[[nodiscard]] inline Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }

/// `v` turned a quarter counter-clockwise: the left normal of a direction.
[[nodiscard]] inline Vec2 left_normal(const Vec2& v) { return {-v.y(), v.x()}; }

[[nodiscard]] inline Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Composes a pose with an increment expressed in that pose's own frame.
[[nodiscard]] inline Pose2 compose(const Pose2& p, const Pose2& d) {
  const Vec2 t = rotate({d.x_m, d.y_m}, p.theta_rad);
  return {p.x_m + t.x(), p.y_m + t.y(), wrap_angle(p.theta_rad + d.theta_rad)};
}

/// A straight segment from a to b.
struct Segment {
  Vec2 a, b;
};

/// Distance from point p to the segment a-b.
[[nodiscard]] inline double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// The four corners of a box of `size` (width, height) centred on `center` and turned by
/// `angle_rad`, counter-clockwise from the (-w/2, -h/2) corner: the centre plus or minus its
/// two turned half-sides.
[[nodiscard]] inline std::array<Vec2, 4> box_corners(const Vec2& center, const Vec2& size, double angle_rad) {
  const Vec2 hx = rotate({size.x() / 2, 0}, angle_rad), hy = rotate({0, size.y() / 2}, angle_rad);
  return {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
}

/// An axis-aligned rectangle [x0, x1] x [y0, y1].
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  [[nodiscard]] bool contains(const Vec2& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
  [[nodiscard]] Vec2 center() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double height() const { return y1 - y0; }
  /// Distance from p to the rectangle (0 inside).
  [[nodiscard]] double distance(const Vec2& p) const {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
  }
};

}  // namespace edi
