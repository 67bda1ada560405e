#include "edi/behaviors/features.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace edi::behaviors {
namespace {

constexpr int kThetaBins = 90;   // 2 deg
constexpr double kRhoBin = 0.05;
constexpr double kPerRhoBin = 1.0 / kRhoBin;

// The normal of a line with direction `angle`.
Vec2 normal_of(double angle) { return {-std::sin(angle), std::cos(angle)}; }

// Where an echo would be if it lay on the line with normal n: a cone whose axis meets the
// line at incidence a returns the range of its edge nearest the normal, r = D / cos(a - h)
// (D the distance along the normal, h the half-cone), or D itself once the normal is
// inside the cone; the echo sits on the axis at r, at D cos(a) / cos(a - h) from the line's
// foot. Put back: moved along the normal by what the cone took off.
struct Cone {
  double half, cos_half;
  explicit Cone(double full_rad) : half(full_rad / 2), cos_half(std::cos(full_rad / 2)) {}
};
Vec2 on_wall(const Vec2& p, const Vec2& origin, const Vec2& n, const Cone& cone) {
  const Vec2 ray = p - origin;
  const double r = ray.norm();
  if (r < 1e-6) return p;
  const double along_n = ray.dot(n), c = std::min(1.0, std::abs(along_n) / r);
  // With the normal well inside the cone, acos(c) < half and D is r: no need to ask.
  const double depth = c > cone.cos_half + 1e-12 ? r : r * std::cos(std::max(0.0, std::acos(c) - cone.half));  // D
  return p + (along_n >= 0 ? 1.0 : -1.0) * (depth - std::abs(along_n)) * n;
}

// The Hough vote's angles: the normal's cosine and sine for each of kThetaBins bins.
struct ThetaTable {
  double cs[kThetaBins], sn[kThetaBins];
  ThetaTable() {
    for (int t = 0; t < kThetaBins; ++t) {
      const double normal = t * std::numbers::pi / kThetaBins;
      cs[t] = std::cos(normal), sn[t] = std::sin(normal);
    }
  }
};

// The Hough vote over the echoes not yet used: the (theta, rho) cell with the most votes,
// ties going to the cell that reached that count first, voting echo by echo and, for each
// echo, angle by angle. Each echo's cells are found once, and the votes counted once; the
// echoes a wall takes are then taken out of the counts. A cell reached its count with the
// vote of the last echo in it, so among the fullest cells the earliest (last echo, angle)
// is the one a vote in echo order would have found first.
struct Vote {
  int count = 0, theta = 0, rho = 0;
};
// Counts are 16 bits wide for up to 32,767 echoes (the mind keeps 300): the scans for the
// fullest cell then take eight at a time.
template <typename Count>
class HoughVote {
 public:
  HoughVote(const std::vector<Vec2>& pts, const FeatureDef& def)
      : n_(pts.size()), rho_bins_(static_cast<int>(2 * def.max_range_m / kRhoBin) + 2),
        cell_(static_cast<std::size_t>(kThetaBins) * n_), count_(static_cast<std::size_t>(kThetaBins * rho_bins_)), out_(n_, 0) {
    static const ThetaTable table;
    std::vector<double> xs(n_), ys(n_), at(n_);
    for (std::size_t k = 0; k < n_; ++k) xs[k] = pts[k].x(), ys[k] = pts[k].y();
    // Four partial counts, echo k in count k % 4: successive echoes of one wall fall in
    // one cell, and a single count would wait on its own last increment.
    std::vector<Count> part(4 * static_cast<std::size_t>(rho_bins_));
    const auto bins = static_cast<std::size_t>(rho_bins_);
    for (int t = 0; t < kThetaBins; ++t) {
      // floor((rho + max_range) / kRhoBin) is the cell. The product by the reciprocal is
      // within a few ulps of the quotient: only that close to a cell's edge does it
      // divide, so each echo falls in the cell it would by division.
      const double c = table.cs[t], sn = table.sn[t], m = def.max_range_m;
      for (std::size_t k = 0; k < n_; ++k) at[k] = (xs[k] * c + ys[k] * sn + m) * kPerRhoBin;
      int* cells = cell_.data() + static_cast<std::size_t>(t) * n_;
      for (std::size_t k = 0; k < n_; ++k) {
        double x = at[k];
        if (!(x >= 0 && x < rho_bins_)) {
          cells[k] = -1;
          continue;
        }
        const double frac = x - static_cast<int>(x), edge = 1e-9 * (1.0 + x);
        if (frac < edge || frac > 1.0 - edge) x = (xs[k] * c + ys[k] * sn + m) / kRhoBin;
        cells[k] = x >= 0 && x < rho_bins_ ? static_cast<int>(x) : -1;
      }
      std::fill(part.begin(), part.end(), 0);
      for (std::size_t k = 0; k < n_; ++k)
        if (cells[k] >= 0) ++part[(k % 4) * bins + static_cast<std::size_t>(cells[k])];
      Count* row = &count_[static_cast<std::size_t>(t) * bins];
      for (std::size_t r = 0; r < bins; ++r) row[r] = static_cast<Count>(part[r] + part[bins + r] + part[2 * bins + r] + part[3 * bins + r]);
    }
  }

  // The winning cell among the echoes not `used`.
  Vote best(const std::vector<char>& used) {
    for (std::size_t k = 0; k < n_; ++k)
      if (used[k] && !out_[k]) take_out(k);
    const auto bins = static_cast<std::size_t>(rho_bins_);
    Count most = 0;
    Count row_most[kThetaBins];
    for (int t = 0; t < kThetaBins; ++t) {
      const Count* row = &count_[static_cast<std::size_t>(t) * bins];
      Count m = 0;
      for (std::size_t r = 0; r < bins; ++r) m = std::max(m, row[r]);
      row_most[t] = m, most = std::max(most, m);
    }
    Vote win;
    if (most == 0) return win;
    std::size_t win_last = n_;
    for (int t = 0; t < kThetaBins; ++t) {
      if (row_most[t] != most) continue;
      const Count* row = &count_[static_cast<std::size_t>(t) * bins];
      const int* cells = cell_.data() + static_cast<std::size_t>(t) * n_;
      for (int r = 0; r < rho_bins_; ++r) {
        if (row[r] != most) continue;
        std::size_t last = n_ - 1;
        while (out_[last] || cells[last] != r) --last;
        // One angle's cells never share their last echo; a later angle loses a tie.
        if (last < win_last) win = {static_cast<int>(most), t, r}, win_last = last;
      }
    }
    return win;
  }

 private:
  void take_out(std::size_t k) {
    out_[k] = 1;
    for (int t = 0; t < kThetaBins; ++t) {
      const int r = cell_[static_cast<std::size_t>(t) * n_ + k];
      if (r >= 0) --count_[static_cast<std::size_t>(t * rho_bins_ + r)];
    }
  }

  std::size_t n_;
  int rho_bins_;
  std::vector<int> cell_;   // [theta][echo]: the rho cell, -1 off the grid
  std::vector<Count> count_;  // [theta][rho]: votes of the echoes still in
  std::vector<char> out_;   // echoes taken out of count_
};

// Whether an echo `off` from a line (along its normal) can come within `tol` of it once
// put back on the wall, which moves it by at most `shift` along the normal: a test that
// spares on_wall for the echoes of other walls. The margin covers rounding.
bool may_be_on(double off, double shift, double tol) { return std::abs(off) < tol + shift + 1e-9; }

template <typename Count>
std::optional<WallPercept> best_line(const std::vector<Vec2>& pts, const std::vector<Vec2>* origins, std::vector<char>& used, HoughVote<Count>& hough,
                                     const FeatureDef& def) {
  const Vote vote = hough.best(used);
  const int best = vote.count, best_t = vote.theta, best_r = vote.rho;
  if (best < def.min_support / 2) return std::nullopt;
  // Refine: total least squares on the points near the voted line, twice; with the
  // transducers' places known, then on the echoes put back where the cones saw them, each
  // pass putting them back to a better line, until the line stands still.
  double normal = best_t * std::numbers::pi / kThetaBins;
  double rho = (best_r + 0.5) * kRhoBin - def.max_range_m;
  std::vector<Vec2> in;
  std::vector<std::size_t> which;
  const double cos_askew = std::cos(def.max_incidence_rad);
  const Cone cone(def.cone_rad);
  // The echoes on the line, between `lo` and `hi` along it, and the line refitted to them.
  const auto refine = [&](double lo, double hi) {
    for (int pass = 0; pass < (origins ? 10 : 2); ++pass) {
      const double tol = pass == 0 ? std::max(def.inlier_m, kRhoBin) : def.inlier_m;
      const Vec2 nn{std::cos(normal), std::sin(normal)}, dd{-nn.y(), nn.x()};
      in.clear(), which.clear();
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (used[k]) continue;
        const double t = pts[k].dot(dd);
        if (t < lo || t > hi) continue;
        Vec2 q = pts[k];
        if (pass >= 2) {
          // An echo from a beam far askew of the line says little of it: not fitted.
          const Vec2 ray = pts[k] - (*origins)[k];
          const double along_n = std::abs(ray.dot(nn)), r = ray.norm();
          if (along_n < cos_askew * r) continue;
          // Putting an echo back moves it along the normal by at most r - |ray . n|.
          if (!may_be_on(pts[k].dot(nn) - rho, r - along_n, tol)) continue;
          q = on_wall(pts[k], (*origins)[k], nn, cone);
        }
        if (std::abs(q.dot(nn) - rho) < tol) in.push_back(q), which.push_back(k);
      }
      if (static_cast<int>(in.size()) < def.min_support) return false;
      Vec2 mean{0, 0};
      for (const auto& p : in) mean += p;
      mean /= static_cast<double>(in.size());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& p : in) cov += (p - mean) * (p - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
      Vec2 n = es.eigenvectors().col(0);  // smallest eigenvalue: the normal
      // (Of the two normals, the one nearer the last: the window along the line keeps its
      // sense.)
      if (n.dot(nn) < 0) n = -n;
      const double turned = std::abs(std::remainder(std::atan2(n.y(), n.x()) - normal, std::numbers::pi));
      normal = std::atan2(n.y(), n.x());
      rho = mean.dot(n);
      if (pass >= 3 && turned < 1e-3) break;
    }
    return true;
  };
  double lo = -INFINITY, hi = INFINITY;
  if (!refine(lo, hi)) return std::nullopt;
  // Echoes on one line with a gap wider than any door between them are not one wall: a
  // cart's face in the corridor and a shelf's end in the library beyond, seen from the
  // doorway, line up. The wall is the run with the most echoes, refitted alone; the other
  // runs stay in for a line of their own.
  {
    const Vec2 dd{-std::sin(normal), std::cos(normal)};
    std::vector<double> t;
    t.reserve(in.size());
    for (const auto& p : in) t.push_back(p.dot(dd));
    std::sort(t.begin(), t.end());
    std::size_t best_from = 0, best_n = 0, from = 0;
    for (std::size_t k = 1; k <= t.size(); ++k)
      if (k == t.size() || t[k] - t[k - 1] > def.max_door_m) {
        if (k - from > best_n) best_n = k - from, best_from = from;
        from = k;
      }
    if (best_n < t.size()) {
      lo = t[best_from] - def.inlier_m, hi = t[best_from + best_n - 1] + def.inlier_m;
      const std::vector<std::size_t> all = which;
      if (!refine(lo, hi)) {
        // Too few for a wall: the echoes are spent, and no wall is seen.
        for (std::size_t k : all) used[k] = 1;
        return WallPercept{};
      }
    }
  }
  for (std::size_t k : which) used[k] = 1;
  // The askew echoes left out of the fit are still this wall's: not to be fitted again as
  // a line of their own.
  if (origins) {
    const Vec2 nn{std::cos(normal), std::sin(normal)}, dd{-nn.y(), nn.x()};
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (used[k]) continue;
      if (const double t = pts[k].dot(dd); t < lo || t > hi) continue;
      const Vec2 ray = pts[k] - (*origins)[k];
      if (!may_be_on(pts[k].dot(nn) - rho, ray.norm() - std::abs(ray.dot(nn)), def.inlier_m)) continue;
      if (std::abs(on_wall(pts[k], (*origins)[k], nn, cone).dot(nn) - rho) < def.inlier_m) used[k] = 1;
    }
  }
  WallPercept w;
  w.angle_rad = std::fmod(normal + std::numbers::pi / 2 + 2 * std::numbers::pi, std::numbers::pi);
  const Vec2 dir{std::cos(w.angle_rad), std::sin(w.angle_rad)};
  const Vec2 n = normal_of(w.angle_rad);
  w.rho_m = 0;
  for (const auto& p : in) w.rho_m += p.dot(n);
  w.rho_m /= static_cast<double>(in.size());
  for (const auto& p : in) w.along.push_back(p.dot(dir));
  std::sort(w.along.begin(), w.along.end());
  w.a = w.rho_m * n + w.along.front() * dir;
  w.b = w.rho_m * n + w.along.back() * dir;
  w.support = static_cast<int>(in.size());
  return w;
}

// Whether a beam crossed the line {p : p . n = rho} between `from` and `to` along `dir`, and
// went on at least `through` beyond it, away from the robot (at the origin).
bool seen_through(const std::deque<Segment>& beams, const Vec2& dir, const Vec2& n, double rho, double from, double to, double through) {
  const double side = rho >= 0 ? 1.0 : -1.0;  // the far side of the line from the robot
  for (const auto& b : beams) {
    const double sa = b.a.dot(n) - rho, sb = b.b.dot(n) - rho;
    if (side * sa >= 0 || side * sb < through) continue;
    const Vec2 x = b.a + (b.b - b.a) * (sa / (sa - sb));
    const double t = x.dot(dir);
    if (t > from && t < to) return true;
  }
  return false;
}

}  // namespace

Percepts extract_features(const std::deque<Vec2>& points, const FeatureDef& def, const std::deque<Segment>* beams,
                          const std::deque<Vec2>* origins) {
  Percepts out;
  std::vector<Vec2> pts, from;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k].norm() >= def.max_range_m) continue;
    pts.push_back(points[k]);
    if (origins) from.push_back((*origins)[k]);
  }
  std::vector<char> used(pts.size(), 0);
  const auto fit_walls = [&](auto&& hough) {
    for (int k = 0; k < def.max_walls; ++k) {
      auto w = best_line(pts, origins ? &from : nullptr, used, hough, def);
      if (!w) break;
      if ((w->b - w->a).norm() >= def.min_length_m) out.walls.push_back(std::move(*w));
    }
  };
  // (No echoes on the trail yet, in the first cycles: no walls, and no vote.)
  if (!pts.empty() && pts.size() <= static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max()))
    fit_walls(HoughVote<std::int16_t>(pts, def));
  else if (!pts.empty())
    fit_walls(HoughVote<int>(pts, def));

  // Corridor: the best-supported pair of parallel walls on either side of the robot.
  for (std::size_t i = 0; i < out.walls.size(); ++i)
    for (std::size_t j = i + 1; j < out.walls.size(); ++j) {
      const auto& p = out.walls[i];
      const auto& q = out.walls[j];
      double diff = std::abs(p.angle_rad - q.angle_rad);
      diff = std::min(diff, std::numbers::pi - diff);
      if (diff > def.parallel_rad) continue;
      // Express both in one axis direction: the one closer to the robot's heading.
      double axis = p.angle_rad > std::numbers::pi / 2 ? p.angle_rad - std::numbers::pi : p.angle_rad;
      const Vec2 n = normal_of(axis);
      const double dp = ((p.a + p.b) / 2).dot(n), dq = ((q.a + q.b) / 2).dot(n);
      if (dp * dq >= 0) continue;  // not on opposite sides
      const double width = std::abs(dp - dq);
      if (width < def.min_corridor_m || width > def.max_corridor_m) continue;
      const int support = p.support + q.support;
      if (out.corridor && out.corridor->support >= support) continue;
      // Average the two directions for the axis.
      double qa = q.angle_rad > std::numbers::pi / 2 ? q.angle_rad - std::numbers::pi : q.angle_rad;
      if (qa - axis > std::numbers::pi / 2) qa -= std::numbers::pi;
      if (axis - qa > std::numbers::pi / 2) qa += std::numbers::pi;
      axis = (axis * p.support + qa * q.support) / support;
      out.corridor = CorridorPercept{axis, (dp + dq) / 2, width, support};
    }

  // Doors: gaps of door width between echoes along a wall, with wall on both sides (and,
  // given the beams, one seen through).
  for (const auto& w : out.walls) {
    const Vec2 dir{std::cos(w.angle_rad), std::sin(w.angle_rad)};
    const Vec2 n = normal_of(w.angle_rad);
    for (std::size_t k = 0; k + 1 < w.along.size(); ++k) {
      const double gap = w.along[k + 1] - w.along[k];
      if (gap < def.min_door_m || gap > def.max_door_m) continue;
      const auto before = static_cast<long>(k + 1);
      const auto after = static_cast<long>(w.along.size() - k - 1);
      if (before < 3 || after < 3) continue;
      if (beams && !seen_through(*beams, dir, n, w.rho_m, w.along[k], w.along[k + 1], def.through_m)) continue;
      const double mid = (w.along[k] + w.along[k + 1]) / 2;
      out.doors.push_back({w.rho_m * n + mid * dir, w.angle_rad, gap});
    }
  }
  return out;
}

}  // namespace edi::behaviors
