#include "edi/behaviors/localization.hpp"

#include "localization_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace edi::behaviors {
namespace {

using detail::band;
using detail::heading_fit;
using detail::kPi;
// A localizer whose best agreement with H is below this is taken for a mismatch (a wall the
// map lacks, a wall fitted across a junction) and not used. Lower, a row of people and a
// cart along a corridor, some way before its wall, fits the edge of a grown H and draws it
// toward the wall fit by fit. Pinned by "localization: a row of things before a wall does
// not pull H onto the wall".
constexpr float kMinMatch = 0.75f;
// How far a wall fitted to sonar echoes may be from the face that returned them.
constexpr double kWallFit_m = 0.1;
// How far past a map wall's ends, beyond the map's uncertainty, a wall seen may reach
// and still be that wall.
constexpr double kAlongSlack_m = 0.6;
// How far apart, in map uncertainties, two walls of the map may put the robot. Each wall
// is off on its own, by up to the uncertainty, but both at the bound and opposite ways is
// rare: for errors spread over a disc of that radius, their difference across has a
// standard deviation of about half the uncertainty, and 1.0 is two of them. Wider, a row
// of things before the far wall passes for the wall, with the near wall seen across, and
// draws H across; leaving out a true wall of a rare pair costs only a cycle's fusion.
// Pinned by "localization: a row of things seen with the far wall across is not both
// walls".
constexpr double kPairSpread = 1.0;
// How much more two walls seen at once may turn off the directions of the map's walls they
// are matched to than each other: what a line fitted to sonar echoes over a metre or two
// is off, and more.
constexpr double kPairAngle_rad = 0.14;  // 8 deg
// H has one heading when the mean heading vector over its 0.8-cut is this long: its cells
// within about 20 deg of one another (cos 20 deg).
constexpr double kOneHeading = 0.94;

// How far off H's heading a wall seen may be matched to a wall of the map.
double match_heading_tol(const LocationEstimate& e, const LocalizationDef& d) {
  return e.half_theta_rad + d.theta_core_rad + d.theta_support_rad;
}

// How far, along `n` (world frame), the robot would have to be from `est` for the wall
// percept `w` to be the face of a wall of the map: the nearest such wall on its side, in
// a direction the localizer would match it to (within `tol_rad`) and overlapping it
// along; nothing when none is.
std::optional<double> implied_shift(const WallPercept& w, const Pose2& est, const Vec2& n, const ApproximateMap& map,
                                    double tol_rad, double cone_rad) {
  const double angle = est.theta_rad + w.angle_rad;
  const Vec2 np{-std::sin(angle), std::cos(angle)};  // the percept's normal: rho is along it
  const auto [wa, wb] = detail::surface_ends(w, cone_rad);
  const Vec2 a = est.position() + rotate(wa, est.theta_rad), b = est.position() + rotate(wb, est.theta_rad);
  const double tol = map.uncertainty_m + kAlongSlack_m;
  std::optional<double> best;
  for (const auto& mw : map.walls) {
    if (std::abs(std::remainder(mw.angle_rad - angle, kPi)) > tol_rad) continue;
    const Vec2 dir = unit(mw.angle_rad), nm = left_normal(dir);
    const double t0 = std::min(dir.dot(mw.a), dir.dot(mw.b)), t1 = std::max(dir.dot(mw.a), dir.dot(mw.b));
    const double s0 = std::min(dir.dot(a), dir.dot(b)), s1 = std::max(dir.dot(a), dir.dot(b));
    if (t1 + tol < s0 || t0 - tol > s1) continue;
    const double seen = np.dot(nm) >= 0 ? w.rho_m : -w.rho_m;  // along nm
    const double line = nm.dot(mw.a - est.position());
    if (line * seen <= 0) continue;  // the other side of the robot
    const double shift = (line - std::copysign(mw.thickness_m / 2, line) - seen) * (nm.dot(n) >= 0 ? 1.0 : -1.0);
    if (!best || std::abs(shift) < std::abs(*best)) best = shift;
  }
  return best;
}

// How far (signed, radians) the percept `w` seen from `est` turns off the direction of the
// map's wall nearest it in direction (within `tol_rad`); nothing when none is that near.
std::optional<double> off_map_direction(const WallPercept& w, const Pose2& est, const ApproximateMap& map,
                                        double tol_rad) {
  std::optional<double> best;
  for (const auto& mw : map.walls) {
    const double d = std::remainder(est.theta_rad + w.angle_rad - mw.angle_rad, kPi);
    if (std::abs(d) <= tol_rad && (!best || std::abs(d) < std::abs(*best))) best = d;
  }
  return best;
}

}  // namespace

ApproximateMap ApproximateMap::from(const PriorMap& map, double uncertainty_m) {
  ApproximateMap m;
  m.size = map.size;
  m.uncertainty_m = uncertainty_m;
  for (const auto& w : map.walls) {
    const Vec2 d = w.b - w.a;
    if (d.norm() < 0.3) continue;
    m.walls.push_back({w.a, w.b, std::atan2(d.y(), d.x()), w.thickness_m});
  }
  // The long faces of the furniture the map knows (a library's shelves, a bar counter) are
  // walls to the sonars: matched to nothing, they would be matched to a wall a metre off.
  for (const auto& f : map.furniture) {
    if (f.circle) continue;
    const auto c = box_corners(f.center, f.size, f.angle_rad);
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = c[k], b = c[(k + 1) % 4], d = b - a;
      if (d.norm() >= 1.0) m.walls.push_back({a, b, std::atan2(d.y(), d.x()), 0.0});
    }
  }
  for (const auto& d : map.doors) {
    if (d.position_known)
      m.doors.push_back({d.id, d.at, d.wall_angle_rad, d.width_m});
    else
      m.unplaced.push_back(door_stretch(map, d));
  }
  return m;
}

std::unique_ptr<FuzzyLocation> make_location(const ApproximateMap& map, const Belief& belief,
                                             const LocalizationDef& def) {
  switch (def.kind) {
    case LocalizationDef::Kind::grid: return std::make_unique<GridLocation>(map, belief, def);
    case LocalizationDef::Kind::triangular: return std::make_unique<TriangularLocation>(map, belief, def);
    case LocalizationDef::Kind::none: break;
  }
  return nullptr;
}

// ---------------------------------------------------------------- the grid

GridLocation::GridLocation(const ApproximateMap& map, const Belief& belief, const LocalizationDef& def)
    : map_(map), def_(def) {
  origin_ = {-1.0, -1.0};  // a metre of margin round the floor
  nx_ = std::max(1, static_cast<int>(std::ceil((map.size.x() + 2.0) / def_.cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((map.size.y() + 2.0) / def_.cell_m)));
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  height_.assign(n, 0.0f), heading_.assign(n, static_cast<float>(belief.pose.theta_rad)),
      heading_width_.assign(n, 0.0f);
  rx_.assign(n, 0.0f);
  ry_.assign(n, 0.0f);
  if (belief.kind == Belief::Kind::ignorance) {
    set_vacuous();
  } else {
    // Imprecise (Fig. 11c): possible throughout the declared extent, then falling off over
    // a cell and a half; an exact belief is the cells about the pose.
    const double ex = belief.kind == Belief::Kind::exact ? 0.0 : belief.sigma_x_m;
    const double ey = belief.kind == Belief::Kind::exact ? 0.0 : belief.sigma_y_m;
    const double et =
        belief.kind == Belief::Kind::exact ? deg_to_rad(2.0) : std::max(deg_to_rad(2.0), belief.sigma_theta_rad);
    const double fall = 1.5 * def_.cell_m;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Vec2 c = cell_center(i, j);
        const double u = std::max(0.0, std::abs(c.x() - belief.pose.x_m) - ex),
                     v = std::max(0.0, std::abs(c.y() - belief.pose.y_m) - ey);
        const double mu = std::max(0.0, 1.0 - std::max(u, v) / fall);
        height_[idx(i, j)] = static_cast<float>(std::max(def_.bias, mu));
        heading_width_[idx(i, j)] = static_cast<float>(et);
      }
    const float top = *std::max_element(height_.begin(), height_.end());
    for (auto& v : height_) v = std::max(static_cast<float>(def_.bias), v / top);
    act_ = full();
    recompute_box();
  }
  update_estimate();
}

void GridLocation::set_vacuous() {
  std::fill(height_.begin(), height_.end(), 1.0f);
  std::fill(heading_.begin(), heading_.end(), 0.0f);
  std::fill(heading_width_.begin(), heading_width_.end(), static_cast<float>(kPi));
  std::fill(rx_.begin(), rx_.end(), 0.0f);
  std::fill(ry_.begin(), ry_.end(), 0.0f);
  act_ = full();
}

GridLocation::Localizer GridLocation::blank_localizer(float floor) const { return blank_localizer(floor, full()); }

GridLocation::Localizer GridLocation::blank_localizer(float floor, const Box& box) const {
  Localizer l;
  l.box = box;
  const auto n =
      static_cast<std::size_t>(std::max(0, box.width())) * static_cast<std::size_t>(std::max(0, box.height()));
  l.h.assign(n, floor);
  l.theta.assign(n, 0.0f);
  l.ambiguous.assign(n, 0);
  l.floor = floor;
  return l;
}

void GridLocation::recompute_box() {
  // Cells all but impossible (under 0.05) are taken as impossible: the box holds the rest.
  const auto bias = static_cast<float>(def_.bias);
  Box b{nx_, -1, ny_, -1};
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) {
      float& v = height_[idx(i, j)];
      const Vec2 c = cell_center(i, j) + carry_;
      if (c.x() < 0 || c.y() < 0 || c.x() > map_.size.x() || c.y() > map_.size.y())
        v = bias;  // the robot is on the floor
      if (v < 0.05f) v = std::min(v, bias);
      if (v > bias * 1.001f) {
        b.i0 = std::min(b.i0, i);
        b.i1 = std::max(b.i1, i);
        b.j0 = std::min(b.j0, j);
        b.j1 = std::max(b.j1, j);
      }
    }
  if (b.i1 < 0 && !height_.empty()) {
    // Nothing on the floor is possible any more: H had the robot where it cannot be (dead
    // reckoning carried a wrong mode through a wall and off the floor). Start again from
    // ignorance, as when no wall fits.
    set_vacuous();
    estimate_.reliability = 0;
    return;
  }
  act_ = b;
}

// Which of several matches about as good a cell keeps must not depend on the order the map
// lists its walls and doors in (a mirrored floor lists them the other way round). While
// headings are open (from ignorance, or H spread over headings), a second pass over the
// matches marks the cells where another match about as good implies a heading far from
// the best one: fuse() narrows their position but not their heading. Pinned by
// "localization: from ignorance, which wall the map lists first does not choose the
// heading".
bool GridLocation::headings_open() const {
  return estimate_.vacuous || estimate_.half_theta_rad > deg_to_rad(20) || !one_heading();
}

bool GridLocation::one_heading() const { return !estimate_.vacuous && estimate_.heading_resultant >= kOneHeading; }

void GridLocation::wall_localizer(const WallPercept& w, Localizer& l) const {
  wall_matches(w, l, Pass::best);
  if (headings_open()) wall_matches(w, l, Pass::ambiguity);
}

void GridLocation::door_localizer(const DoorPercept& p, Localizer& l) const {
  door_matches(p, l, Pass::best);
  if (headings_open()) door_matches(p, l, Pass::ambiguity);
}

void GridLocation::match(Localizer& l, std::size_t r, float fit, double theta, Pass pass) const {
  if (pass == Pass::best) {
    if (fit > l.h[r]) {
      l.h[r] = fit;
      l.theta[r] = static_cast<float>(theta);
    }
    return;
  }
  constexpr float kAsGood = 0.05f;
  if (fit > l.floor && fit >= l.h[r] - kAsGood &&
      std::abs(wrap_angle(theta - l.theta[r])) > def_.theta_core_rad + def_.theta_support_rad)
    l.ambiguous[r] = 1;
}

void GridLocation::wall_matches(const WallPercept& w, Localizer& l, Pass pass) const {
  const double phi = w.angle_rad;
  const double core = map_.uncertainty_m + def_.cell_m, slope = 2 * def_.cell_m;
  // While tracking, a wall seen lies within the map's wall as far as its surface may end
  // (a tighter test clips H along the wall and draws a good estimate off); from
  // ignorance, as far as its echoes go: a tight test is what tells one place from another
  // there. Pinned by "localization: while tracking, a wall seen may run past the map's wall
  // end by the cone's smear" and "levels: localize_ignorance: from the vacuous location to
  // the true pose".
  const auto ends = !one_heading() ? std::make_pair(w.a, w.b) : detail::surface_ends(w, def_.sonar_cone_rad);
  for (const auto& mw : map_.walls) {
    const Vec2 dir = unit(mw.angle_rad), n = left_normal(dir);
    const double dw = n.dot(mw.a), t0 = std::min(dir.dot(mw.a), dir.dot(mw.b)),
                 t1 = std::max(dir.dot(mw.a), dir.dot(mw.b));
    for (int k = 0; k < 2; ++k) {
      const double theta = wrap_angle(mw.angle_rad - phi + k * kPi);
      if (one_heading() && std::abs(wrap_angle(theta - estimate_.pose.theta_rad)) > match_heading_tol(estimate_, def_))
        continue;
      // The robot is on the line n . r = dw -+ rho, placed along the wall so that the
      // percept overlaps the wall.
      // (The percept is the wall's face: the robot is half a thickness further from the line.)
      const double rho = w.rho_m + (w.rho_m >= 0 ? 1.0 : -1.0) * mw.thickness_m / 2;
      const double target = dw - (k == 0 ? 1.0 : -1.0) * rho;
      const double s1 = dir.dot(rotate(ends.first, theta)), s2 = dir.dot(rotate(ends.second, theta));
      // A wall seen is a part of a wall of the map: it lies within it, give or take.
      const double tol = map_.uncertainty_m + kAlongSlack_m;
      const double lo = t0 - std::min(s1, s2) - tol, hi = t1 - std::max(s1, s2) + tol;
      if (hi < lo) continue;
      // The band's corners, for the cells to visit.
      const double e = core + slope;
      const Vec2 corners[4] = {lo * dir + (target - e) * n, hi * dir + (target - e) * n, lo * dir + (target + e) * n,
                               hi * dir + (target + e) * n};
      double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
      for (const Vec2& c0 : corners) {
        const Vec2 c = c0 - carry_;  // cells stand carry_ behind where they are
        x0 = std::min(x0, c.x());
        y0 = std::min(y0, c.y());
        x1 = std::max(x1, c.x());
        y1 = std::max(y1, c.y());
      }
      const int i0 = std::max(l.box.i0, static_cast<int>((x0 - origin_.x()) / def_.cell_m)),
                i1 = std::min(l.box.i1, static_cast<int>((x1 - origin_.x()) / def_.cell_m));
      const int j0 = std::max(l.box.j0, static_cast<int>((y0 - origin_.y()) / def_.cell_m)),
                j1 = std::min(l.box.j1, static_cast<int>((y1 - origin_.y()) / def_.cell_m));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const Vec2 c = cell_center(i, j) + carry_;
          const double t = dir.dot(c);
          if (t < lo || t > hi) continue;
          const auto mu = static_cast<float>(band(std::abs(n.dot(c) - target), core, slope));
          const std::size_t q = idx(i, j), r = l.at(i, j);
          // Several walls may explain the percept: their union, each with its heading,
          // weighed by how well that heading fits the cell's.
          const auto fit =
              static_cast<float>(mu * heading_fit(wrap_angle(theta - heading_[q]),
                                                  heading_width_[q] + def_.theta_core_rad, def_.theta_support_rad));
          match(l, r, fit, theta, pass);
        }
    }
  }
}

void GridLocation::door_matches(const DoorPercept& p, Localizer& l, Pass pass) const {
  const double core = map_.uncertainty_m + def_.cell_m / 2 + 0.1, slope = 2 * def_.cell_m;
  // Where the gap is, as far as H can tell: on the stretch where an unplaced door may be, it
  // may be that door, and says nothing.
  if (one_heading()) {
    const Vec2 seen = estimate_.pose.position() + rotate(p.center, estimate_.pose.theta_rad);
    for (const auto& [a, b] : map_.unplaced)
      if (distance_to_segment(seen, a, b) < 1.0 + std::max(estimate_.half_x_m, estimate_.half_y_m)) return;
  }
  for (const auto& d : map_.doors)
    for (int k = 0; k < 2; ++k) {
      // A gap is that door only if it is about as wide: a sonar cone (25 deg) narrows a gap
      // seen from the side by about a third of the distance to it.
      const double narrowing = 0.35 * p.center.norm() + 0.1;
      if (p.width_m < d.width_m - narrowing || p.width_m > d.width_m + 0.3) break;
      const double theta = wrap_angle(d.wall_angle_rad - p.wall_angle_rad + k * kPi);
      const Vec2 r = d.at - rotate(p.center, theta) - carry_;  // in cell coordinates
      // A validation gate: a gap far from where H has the robot is another opening (the door
      // the map does not place, a gap between boxes), not this door.
      const Vec2 off = r + carry_ - estimate_.pose.position();
      // (At most 2 m: when H's core has spread along a corridor, a door two rooms away is
      // more likely a gap misread than the place.)
      const double gx = std::clamp(estimate_.half_x_m, 1.0, 2.0), gy = std::clamp(estimate_.half_y_m, 1.0, 2.0);
      if (one_heading() && (std::abs(off.x()) > gx || std::abs(off.y()) > gy)) continue;
      const int i0 = std::max(l.box.i0, static_cast<int>((r.x() - core - slope - origin_.x()) / def_.cell_m));
      const int i1 = std::min(l.box.i1, static_cast<int>((r.x() + core + slope - origin_.x()) / def_.cell_m));
      const int j0 = std::max(l.box.j0, static_cast<int>((r.y() - core - slope - origin_.y()) / def_.cell_m));
      const int j1 = std::min(l.box.j1, static_cast<int>((r.y() + core + slope - origin_.y()) / def_.cell_m));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t q = idx(i, j), k2 = l.at(i, j);
          const double mu = band((cell_center(i, j) - r).norm(), core, slope);
          const auto fit =
              static_cast<float>(mu * heading_fit(wrap_angle(theta - heading_[q]),
                                                  heading_width_[q] + def_.theta_core_rad, def_.theta_support_rad));
          match(l, k2, fit, theta, pass);
        }
    }
}

void GridLocation::fuse(const Localizer& l) {
  // Over the active box (elsewhere H is at the bias, and stays there).
  auto lh = [&](int i, int j) { return l.box.contains(i, j) ? l.h[l.at(i, j)] : l.floor; };
  // The matching degree: the height of H ∧ L. A percept that fits no possible pose (a
  // wall of boxes the map does not have) is not used.
  float match = 0.0f;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) match = std::max(match, std::min(height_[idx(i, j)], lh(i, j)));
  if (match < kMinMatch) {
    if (l.floor < 0.1f) rejected_now_ = true;
    return;
  }
  if (l.floor < 0.1f) fused_now_ = true;
  float top = 0.0f;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) {
      const std::size_t q = idx(i, j);
      const float v = lh(i, j);
      if (v > 0.5f && v > l.floor && !(l.box.contains(i, j) && l.ambiguous[l.at(i, j)])) {
        // The heading, where the match is good: towards what the percept implies, and surer.
        // (As far as the cell's own heading is uncertain: from ignorance, all the way.)
        // A heading not known at all (from ignorance) is the percept's: pulled part of the
        // way from the 0 it holds, it would lean towards 0, a preference for one direction
        // of the floor over the others (the symmetry test of localize_ignorance).
        const double pull = heading_width_[q] >= kPi * 0.999f
                                ? 1.0
                                : heading_width_[q] / (heading_width_[q] + def_.theta_core_rad + deg_to_rad(20));
        heading_[q] =
            static_cast<float>(wrap_angle(heading_[q] + pull * wrap_angle(l.theta[l.at(i, j)] - heading_[q])));
        heading_width_[q] =
            std::max(static_cast<float>(deg_to_rad(2.0)),
                     std::min(heading_width_[q], 0.5f * heading_width_[q] + static_cast<float>(deg_to_rad(2.5))));
      }
      height_[q] = std::min(height_[q], v);
      top = std::max(top, height_[q]);
    }
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i)
      height_[idx(i, j)] = std::max(static_cast<float>(def_.bias), height_[idx(i, j)] / top);
  estimate_.reliability = 0.8 * estimate_.reliability + 0.2 * (match - def_.bias);
  recompute_box();
  update_estimate();
}

void GridLocation::observe(const Percepts& percepts) {
  rejected_now_ = fused_now_ = false;
  // Two walls seen at once on either side, parallel, are the map's walls only if they put
  // the robot about the same place: each may be off by the map's uncertainty, no more. When
  // they put it further apart, one is something the map lacks standing along the corridor
  // (a row of people and a cart, before its wall), and fused alone it would draw H across
  // to its edge (a band as wide as the map's uncertainty overlaps a band a metre off).
  // The one that would move the robot further is left out.
  std::vector<char> left_out(percepts.walls.size(), 0);
  if (one_heading()) {
    // "Parallel" as far as the localizer cares: it matches a wall to the map's within H's
    // heading uncertainty and the heading fit's support.
    const double tol = match_heading_tol(estimate_, def_);
    for (std::size_t i = 0; i < percepts.walls.size(); ++i)
      for (std::size_t j = i + 1; j < percepts.walls.size(); ++j) {
        const WallPercept &u = percepts.walls[i], &v = percepts.walls[j];
        if (std::abs(std::remainder(u.angle_rad - v.angle_rad, kPi)) > tol) continue;
        // Two walls of the map seen at once turn off the map's directions alike (by H's
        // heading error): their angle to each other is the map's, within a fit's error. A
        // line further off than that is not a wall of the map: a row of people and the
        // corner of a cart can make a line 20 deg off the corridor's walls, which, matched to
        // the far wall (H's heading known within 5 deg lets a match 35 deg off, heading fit
        // and all), draws H across and round. The one further off is left out. Pinned by
        // "localization: a line 20 deg off the wall seen with it is not a wall of the map".
        const auto du = off_map_direction(u, estimate_.pose, map_, tol),
                   dv = off_map_direction(v, estimate_.pose, map_, tol);
        if (du && dv && std::abs(*du - *dv) > kPairAngle_rad) {
          left_out[std::abs(*du) > std::abs(*dv) ? i : j] = 1;
          continue;
        }
        const double angle = estimate_.pose.theta_rad + u.angle_rad;
        const Vec2 n{-std::sin(angle), std::cos(angle)};
        // Which side each is on, along u's normal (line angles are modulo pi: v's normal
        // may point the other way).
        const double angle_v = estimate_.pose.theta_rad + v.angle_rad;
        const double side_v = (Vec2(-std::sin(angle_v), std::cos(angle_v)).dot(n) >= 0 ? 1.0 : -1.0) * v.rho_m;
        if (u.rho_m * side_v >= 0) continue;
        const auto su = implied_shift(u, estimate_.pose, n, map_, tol, def_.sonar_cone_rad);
        const auto sv = implied_shift(v, estimate_.pose, n, map_, tol, def_.sonar_cone_rad);
        if (!su || !sv || std::abs(*su - *sv) <= kPairSpread * map_.uncertainty_m + kWallFit_m) continue;
        left_out[std::abs(*su) > std::abs(*sv) ? i : j] = 1;
      }
  }
  for (std::size_t k = 0; k < percepts.walls.size(); ++k) {
    const WallPercept& w = percepts.walls[k];
    if (left_out[k] || detail::surface_length(w, def_.sonar_cone_rad) < def_.min_wall_m) continue;
    Localizer l = blank_localizer(static_cast<float>(def_.bias), act_);
    wall_localizer(w, l);
    const bool was_rejected = rejected_now_;
    rejected_now_ = false;
    fuse(l);
    if (rejected_now_ && one_heading()) {
      // Where H puts this wall; a line like one already rejected is the same thing again.
      const double angle = std::fmod(w.angle_rad + estimate_.pose.theta_rad + 4 * kPi, kPi);
      const Vec2 n{-std::sin(angle), std::cos(angle)};
      const double rho = n.dot(estimate_.pose.position() + rotate(w.a, estimate_.pose.theta_rad));
      const bool seen = std::any_of(rejected_lines_.begin(), rejected_lines_.end(), [&](const auto& r) {
        const double da = std::abs(wrap_angle(2 * (r.first - angle))) / 2;  // lines: modulo pi
        return da < deg_to_rad(10) && std::abs(r.second - (std::abs(r.first - angle) > kPi / 2 ? -rho : rho)) < 0.4;
      });
      if (!seen) rejected_lines_.emplace_back(angle, rho);
    }
    rejected_now_ = rejected_now_ || was_rejected;
  }
  for (const auto& d : percepts.doors) {
    if (!def_.use_doors) break;
    Localizer l = blank_localizer(static_cast<float>(def_.door_bias), act_);
    door_localizer(d, l);
    fuse(l);
  }
  // Three seconds of walls that fit nowhere H allows, and none that fits: H is wrong (the
  // robot was moved, or a bad match took it astray). Start again from ignorance, as the
  // paper's robot does. But two walls at least: one alone, seen all that time, is more
  // likely something the map lacks (a cart's side, in view from a doorway) than H wrong.
  if (fused_now_) {
    rejected_ = 0;
    rejected_lines_.clear();
  } else if (rejected_now_ && ++rejected_ >= 30 && rejected_lines_.size() >= 2) {
    set_vacuous();
    rejected_ = 0;
    rejected_lines_.clear();
    estimate_.reliability = 0;
    update_estimate();
  }
}

void GridLocation::update_estimate() {
  // The point estimate: the centroid of the cells near the top (H is normalised, but dead
  // reckoning's dilation and a fresh blob need not reach 1 everywhere).
  float top = 0.0f;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) top = std::max(top, height_[idx(i, j)]);
  const float cut = 0.8f * top;
  double sw = 0, sx = 0, sy = 0, ss = 0, sc = 0, stw = 0;
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  std::size_t above_half = 0;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) {
      const std::size_t q = idx(i, j);
      if (height_[q] >= 0.5f) ++above_half;
      if (height_[q] < cut) continue;
      const Vec2 c = cell_center(i, j);
      const double w = height_[q];
      sw += w;
      sx += w * c.x();
      sy += w * c.y();
      ss += w * std::sin(heading_[q]);
      sc += w * std::cos(heading_[q]);
      stw += w * heading_width_[q];
      x0 = std::min(x0, c.x());
      y0 = std::min(y0, c.y());
      x1 = std::max(x1, c.x());
      y1 = std::max(y1, c.y());
    }
  if (sw <= 0) return;
  // Plus the part of the motion not yet shifted into whole cells.
  estimate_.pose = {sx / sw + carry_.x(), sy / sw + carry_.y(), std::atan2(ss, sc)};
  estimate_.half_x_m = (x1 - x0 + def_.cell_m) / 2;
  estimate_.half_y_m = (y1 - y0 + def_.cell_m) / 2;
  estimate_.half_theta_rad = stw / sw;
  estimate_.heading_resultant = std::hypot(ss, sc) / sw;
  estimate_.vacuous = above_half > height_.size() / 2 && estimate_.half_theta_rad > kPi / 2;
  if (estimate_.vacuous) estimate_.reliability = 0;
}

double GridLocation::membership(const Pose2& p) const {
  const int i = static_cast<int>(std::floor((p.x_m - carry_.x() - origin_.x()) / def_.cell_m));
  const int j = static_cast<int>(std::floor((p.y_m - carry_.y() - origin_.y()) / def_.cell_m));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return 0.0;
  const std::size_t q = idx(i, j);
  return height_[q] * heading_fit(wrap_angle(p.theta_rad - heading_[q]), heading_width_[q], deg_to_rad(10.0));
}

Vec2 GridLocation::nearest_core(const Vec2& p) const {
  float top = 0.0f;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) top = std::max(top, height_[idx(i, j)]);
  Vec2 best = p;
  double d2 = 1e18;
  for (int j = act_.j0; j <= act_.j1; ++j)
    for (int i = act_.i0; i <= act_.i1; ++i) {
      if (height_[idx(i, j)] < 0.8f * top) continue;
      // The cell as a square: the nearest point of it.
      const Vec2 c = cell_center(i, j) + carry_, h{def_.cell_m / 2, def_.cell_m / 2};
      const Vec2 q{std::clamp(p.x(), c.x() - h.x(), c.x() + h.x()), std::clamp(p.y(), c.y() - h.y(), c.y() + h.y())};
      const double e = (q - p).squaredNorm();
      if (e < d2) {
        d2 = e;
        best = q;
      }
    }
  return best;
}

int GridLocation::modes() const {
  // Connected groups (8-neighbourhood) of cells at or above 0.5.
  std::vector<char> seen(height_.size(), 0);
  int groups = 0;
  std::vector<std::pair<int, int>> stack;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      if (seen[idx(i, j)] || height_[idx(i, j)] < 0.5f) continue;
      ++groups;
      stack.push_back({i, j});
      seen[idx(i, j)] = 1;
      while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int u = a + di, v = b + dj;
            if (u < 0 || v < 0 || u >= nx_ || v >= ny_ || seen[idx(u, v)] || height_[idx(u, v)] < 0.5f) continue;
            seen[idx(u, v)] = 1;
            stack.push_back({u, v});
          }
      }
    }
  return groups;
}

}  // namespace edi::behaviors
