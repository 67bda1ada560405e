#include "edi/behaviors/features.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace edi::behaviors {
namespace {

constexpr int kThetaBins = WallVote::kThetaBins;
constexpr double kRhoBin_m = WallVote::kRhoBin_m;
constexpr double kRhoBinsPer_m = 1.0 / kRhoBin_m;

// The normal of a line with direction `angle`.
Vec2 normal_of(double angle) { return {-std::sin(angle), std::cos(angle)}; }

// Where an echo would be if it lay on the line with normal n: a cone whose axis meets the
// line at incidence a returns the range of its edge nearest the normal, r = D / cos(a - h)
// (D the distance along the normal, h the half-cone), or D itself once the normal is
// inside the cone; the echo sits on the axis at r, at D cos(a) / cos(a - h) from the line's
// foot. Put back: moved along the normal by what the cone took off.
struct Cone {
  double cos_half, sin_half;
  explicit Cone(double full_rad) : cos_half(std::cos(full_rad / 2)), sin_half(std::sin(full_rad / 2)) {}
};
// The beams behind the echoes: from each transducer to its echo, and its length.
struct Rays {
  std::vector<Vec2> ray;
  std::vector<double> r;
  Rays(const std::vector<Vec2>& pts, const std::vector<Vec2>& from) {
    ray.reserve(pts.size()), r.reserve(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k) ray.push_back(pts[k] - from[k]), r.push_back(ray.back().norm());
  }
};
Vec2 on_wall(const Vec2& p, const Vec2& ray, double r, const Vec2& n, const Cone& cone) {
  if (r < 1e-6) return p;
  const double along_n = ray.dot(n), c = std::min(1.0, std::abs(along_n) / r);
  // With the normal inside the cone (acos(c) <= h), D is r; else D = r cos(acos(c) - h),
  // which is r (c cos h + sqrt(1 - c^2) sin h).
  const double depth = c >= cone.cos_half ? r : r * (c * cone.cos_half + std::sqrt(1.0 - c * c) * cone.sin_half);  // D
  return p + (along_n >= 0 ? 1.0 : -1.0) * (depth - std::abs(along_n)) * n;
}

// The Hough vote's angles: the normal's cosine and sine for each of kThetaBins bins.
struct ThetaTable {
  double cs[kThetaBins], sn[kThetaBins];
  ThetaTable() {
    for (int t = 0; t < kThetaBins; ++t) {
      const double normal = t * std::numbers::pi / kThetaBins;
      cs[t] = std::cos(normal);
      sn[t] = std::sin(normal);
    }
  }
};
const ThetaTable& theta_table() {
  static const ThetaTable table;
  return table;
}

// One round of the fit over a vote: the cell with the most votes among the echoes not yet
// used by a wall, ties going to the cell that reached that count first, voting echo by echo
// and, for each echo, angle by angle. The echoes a wall takes are taken out of a copy of
// the counts. A cell reached its count with the vote of the last echo in it, so among the
// fullest cells the earliest (last echo, angle) is the one a vote in echo order would have
// found first.
struct Vote {
  int count = 0, theta = 0, rho = 0;
};
class Round {
public:
  // `echoes`: the voting echoes, in the order of the points fitted.
  Round(const WallVote& vote, std::vector<const WallVote::Echo*> echoes)
      : vote_(vote), echoes_(std::move(echoes)), out_(echoes_.size(), 0) {}

  Vote best(const std::vector<char>& used) {
    const std::size_t n = echoes_.size();
    // The echoes newly used come out of a copy of the counts, or, when fewer are left in,
    // the counts are voted again from those (the same counts; clearing them costs about
    // the votes of kClearAsEchoes echoes). Until an echo is used, the vote's own counts.
    constexpr std::size_t kClearAsEchoes = 16;
    std::size_t leaving = 0, staying = 0;
    for (std::size_t k = 0; k < n; ++k) {
      leaving += used[k] && !out_[k];
      staying += !used[k];
    }
    if (leaving > staying + kClearAsEchoes) {
      count_.assign(vote_.counts().size(), 0);
      for (std::size_t k = 0; k < n; ++k)
        if (used[k])
          out_[k] = 1;
        else
          for (const std::int32_t c : echoes_[k]->cell) ++count_[static_cast<std::size_t>(c)];
    }
    if (leaving > 0 && count_.empty()) count_ = vote_.counts();
    for (std::size_t k = 0; k < n; ++k)
      if (used[k] && !out_[k]) take_out(k);
    const std::int16_t* counts = count_.empty() ? vote_.counts().data() : count_.data();
    const auto bins = static_cast<std::size_t>(vote_.rho_bins());
    std::int16_t most = 0;
    std::int16_t row_most[kThetaBins];
    for (int t = 0; t < kThetaBins; ++t) {
      const std::int16_t* row = counts + static_cast<std::size_t>(t) * bins;
      std::int16_t m = 0;
      for (std::size_t r = 0; r < bins; ++r) m = std::max(m, row[r]);
      row_most[t] = m;
      most = std::max(most, m);
    }
    Vote win;
    if (most == 0) return win;
    std::size_t win_last = n;
    for (int t = 0; t < kThetaBins; ++t) {
      if (row_most[t] != most) continue;
      const std::int16_t* row = counts + static_cast<std::size_t>(t) * bins;
      for (std::size_t r = 0; r < bins; ++r) {
        if (row[r] != most) continue;
        std::size_t last = n - 1;
        const auto at = static_cast<std::int32_t>(static_cast<std::size_t>(t) * bins + r);
        while (out_[last] || echoes_[last]->cell[static_cast<std::size_t>(t)] != at) --last;
        // One angle's cells never share their last echo; a later angle loses a tie.
        if (last < win_last) {
          win = {static_cast<int>(most), t, static_cast<int>(r)};
          win_last = last;
        }
      }
    }
    return win;
  }

  std::pair<double, double> line(const Vote& v) const { return vote_.line(v.theta, v.rho); }

private:
  void take_out(std::size_t k) {
    out_[k] = 1;
    for (const std::int32_t c : echoes_[k]->cell) --count_[static_cast<std::size_t>(c)];
  }

  const WallVote& vote_;
  std::vector<const WallVote::Echo*> echoes_;
  std::vector<std::int16_t> count_;  // votes of the echoes still in, once one is out (else the vote's)
  std::vector<char> out_;            // echoes taken out of count_
};

// Whether an echo `off` from a line (along its normal) can come within `tol` of it once
// put back on the wall, which moves it by at most `shift` along the normal: a test that
// spares on_wall for the echoes of other walls. The margin covers rounding.
bool may_be_on(double off, double shift, double tol) { return std::abs(off) < tol + shift + 1e-9; }

std::optional<WallPercept> best_line(const std::vector<Vec2>& pts, const Rays* origins, std::vector<char>& used,
                                     Round& round, const FeatureDef& def) {
  const Vote vote = round.best(used);
  if (vote.count < def.min_support / 2) return std::nullopt;
  // Refine: total least squares on the points near the voted line, twice; with the
  // transducers' places known, then on the echoes put back where the cones saw them, each
  // pass putting them back to a better line, until the line stands still.
  // (Plain variables, not a structured binding: the refits' lambda captures them, which
  // clang 14, the fuzz build's compiler, does not allow of a binding.)
  const auto voted = round.line(vote);
  double normal = voted.first, rho = voted.second;
  std::vector<Vec2> in;
  std::vector<std::size_t> which;
  const double cos_askew = std::cos(def.max_incidence_rad);
  const Cone cone(def.cone_rad);
  // The echoes on the line, between `lo` and `hi` along it, and the line refitted to them.
  // (The echoes not yet used, once: only they are looked at.)
  std::vector<std::uint32_t> unused;
  unused.reserve(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (!used[k]) unused.push_back(static_cast<std::uint32_t>(k));
  in.reserve(unused.size()), which.reserve(unused.size());
  // From the third pass on, the line moves little from pass to pass. A pass that looks at
  // every echo keeps a list of those within kSlack_m of being looked at further (|off| under
  // the bound below); while the line has moved less than kSlack_m from that pass's line (an
  // echo's |off| changes by at most |p| |dn| + |d rho|), the others cannot come nearer than
  // the bound, and the passes look at the list alone, in the same order.
  constexpr double kSlack_m = 0.3;
  double far_m = 0;
  for (const std::uint32_t k : unused) far_m = std::max(far_m, pts[k].norm());
  std::vector<std::uint32_t> near;
  near.reserve(unused.size());
  const auto refine = [&](double lo, double hi) {
    const bool window = std::isfinite(lo) || std::isfinite(hi);
    bool have_near = false;
    Vec2 near_n{0, 0};
    double near_rho = 0;
    for (int pass = 0; pass < (origins ? 10 : 2); ++pass) {
      const double tol = pass == 0 ? std::max(def.inlier_m, kRhoBin_m) : def.inlier_m;
      const Vec2 nn = unit(normal), dd = left_normal(nn);
      const bool use_near =
          pass >= 2 && have_near && far_m * (nn - near_n).norm() + std::abs(rho - near_rho) + 1e-6 < kSlack_m;
      const bool build = pass >= 2 && !use_near;
      if (build) {
        near.clear();
        near_n = nn;
        near_rho = rho;
        have_near = true;
      }
      in.clear(), which.clear();
      for (const std::uint32_t k : use_near ? near : unused) {
        const Vec2& p = pts[k];
        const double off = p.dot(nn) - rho;
        if (pass < 2) {
          if (window)
            if (const double t = p.dot(dd); t < lo || t > hi) continue;
          if (std::abs(off) < tol) in.push_back(p), which.push_back(k);
          continue;
        }
        // Putting an echo back moves it along the normal by at most r - |ray . n|, and the
        // echoes fitted have |ray . n| >= r cos(askew): an echo farther off than that can
        // take it cannot be on the line (the two tests below would say so).
        const double r = origins->r[k], bound = tol + (r - cos_askew * r) + 1e-9;
        if (build && std::abs(off) < bound + kSlack_m) near.push_back(k);
        if (std::abs(off) >= bound) continue;
        if (window)
          if (const double t = p.dot(dd); t < lo || t > hi) continue;
        // An echo from a beam far askew of the line says little of it: not fitted.
        const Vec2& ray = origins->ray[k];
        const double along_n = std::abs(ray.dot(nn));
        if (along_n < cos_askew * r) continue;
        if (!may_be_on(off, r - along_n, tol)) continue;
        const Vec2 q = on_wall(p, ray, r, nn, cone);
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
      const double now = std::atan2(n.y(), n.x()), turned = std::abs(std::remainder(now - normal, std::numbers::pi));
      normal = now;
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
        if (k - from > best_n) {
          best_n = k - from;
          best_from = from;
        }
        from = k;
      }
    if (best_n < t.size()) {
      lo = t[best_from] - def.inlier_m;
      hi = t[best_from + best_n - 1] + def.inlier_m;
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
    const Vec2 nn = unit(normal), dd = left_normal(nn);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (used[k]) continue;
      if (const double t = pts[k].dot(dd); t < lo || t > hi) continue;
      const Vec2& ray = origins->ray[k];
      if (!may_be_on(pts[k].dot(nn) - rho, origins->r[k] - std::abs(ray.dot(nn)), def.inlier_m)) continue;
      if (std::abs(on_wall(pts[k], ray, origins->r[k], nn, cone).dot(nn) - rho) < def.inlier_m) used[k] = 1;
    }
  }
  WallPercept w;
  w.angle_rad = std::fmod(normal + std::numbers::pi / 2 + 2 * std::numbers::pi, std::numbers::pi);
  const Vec2 dir = unit(w.angle_rad);
  const Vec2 n = normal_of(w.angle_rad);
  w.rho_m = 0;
  for (const auto& p : in) w.rho_m += p.dot(n);
  w.rho_m /= static_cast<double>(in.size());
  for (const auto& p : in) w.along.push_back(p.dot(dir));
  std::sort(w.along.begin(), w.along.end());
  // An echo or two beyond a door's width of nothing, at an end, are not wall: too few to
  // be wall past a door (which needs three each side), and as the extent they would make
  // a face longer than it is, which the localizer then fits inside the map's wall by
  // moving the robot along it. Pinned by "features: an echo or two past a door's width of
  // nothing do not lengthen a wall".
  auto strays = [&](auto first, auto last) {
    long k = 0;
    for (auto it = first; it + 1 != last && k < 2; ++it, ++k)
      if (std::abs(*(it + 1) - *it) >= def.min_door_m) return k + 1;
    return 0L;
  };
  if (w.along.size() > 6) {
    const long front = strays(w.along.begin(), w.along.end()), back = strays(w.along.rbegin(), w.along.rend());
    w.along.erase(w.along.end() - back, w.along.end());
    w.along.erase(w.along.begin(), w.along.begin() + front);
  }
  w.a = w.rho_m * n + w.along.front() * dir;
  w.b = w.rho_m * n + w.along.back() * dir;
  w.support = static_cast<int>(w.along.size());
  return w;
}

// Whether a beam crossed the line {p : p . n = rho} between `from` and `to` along `dir`, and
// went on at least `through` beyond it, away from the robot (at the origin).
bool seen_through(const std::deque<Segment>& beams, const Vec2& dir, const Vec2& n, double rho, double from, double to,
                  double through) {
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

// The fit over `pts` (the echoes within range, oldest first: the vote's echoes that are in,
// in order), given their transducers' places `from` (or none) and the beams (or none).
Percepts fit(const std::vector<Vec2>& pts, const std::vector<Vec2>* from, const std::deque<Segment>* beams,
             const WallVote& vote) {
  const FeatureDef& def = vote.def();
  Percepts out;
  std::vector<const WallVote::Echo*> voting;
  voting.reserve(pts.size());
  for (const auto& e : vote.echoes())
    if (e.in) voting.push_back(&e);
  // (No echoes on the trail yet, in the first cycles: no walls.)
  if (!pts.empty()) {
    std::vector<char> used(pts.size(), 0);
    Round round(vote, std::move(voting));
    const std::optional<Rays> rays = from ? std::optional<Rays>(std::in_place, pts, *from) : std::nullopt;
    for (int k = 0; k < def.max_walls; ++k) {
      auto w = best_line(pts, rays ? &*rays : nullptr, used, round, def);
      if (!w) break;
      if ((w->b - w->a).norm() >= def.min_length_m) out.walls.push_back(std::move(*w));
    }
  }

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
    const Vec2 dir = unit(w.angle_rad);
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

}  // namespace

Percepts extract_features(const std::deque<Vec2>& points, const FeatureDef& def, const std::deque<Segment>* beams,
                          const std::deque<Vec2>* origins) {
  std::vector<Vec2> pts, from;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k].norm() >= def.max_range_m) continue;
    pts.push_back(points[k]);
    if (origins) from.push_back((*origins)[k]);
  }
  WallVote vote(def);
  vote.assign(pts);
  return fit(pts, origins ? &from : nullptr, beams, vote);
}

Percepts extract_features(const SensingMemory& trail, WallVote& vote, std::optional<double> axis_rad) {
  vote.update(trail, axis_rad);
  const auto& points = trail.points();
  const auto& origins = trail.origins();
  std::vector<Vec2> pts, from;
  pts.reserve(points.size()), from.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    if (vote.echoes()[k].in) pts.push_back(points[k]), from.push_back(origins[k]);
  return fit(pts, &from, &trail.beams(), vote);
}

WallVote::WallVote(const FeatureDef& def)
    : def_(def),
      extent_m_(def.max_range_m + kReanchor_m + kRhoBin_m),
      rho_bins_(static_cast<int>(2 * extent_m_ / kRhoBin_m) + 2),
      count_(static_cast<std::size_t>(kThetaBins) * static_cast<std::size_t>(rho_bins_) + 1, 0) {}

std::pair<double, double> WallVote::line(int theta, int rho) const {
  const double normal = theta * std::numbers::pi / kThetaBins, at_rho = (rho + 0.5) * kRhoBin_m - extent_m_;
  // In the anchor's frame n . p = rho; a robot-frame point q is at R q + t there, so
  // (R^T n) . q = rho - n . t.
  double robot_normal = wrap_angle(normal - robot_.theta_rad),
         robot_rho = at_rho - (std::cos(normal) * robot_.x_m + std::sin(normal) * robot_.y_m);
  if (robot_normal < 0) {
    robot_normal += std::numbers::pi;
    robot_rho = -robot_rho;
  }
  return {robot_normal, robot_rho};
}

void WallVote::place(Echo& e) const {
  const ThetaTable& table = theta_table();
  const Vec2 p = rotate(e.at - anchor_.position(), -anchor_.theta_rad);
  for (int t = 0; t < kThetaBins; ++t) {
    const double x = (p.x() * table.cs[t] + p.y() * table.sn[t] + extent_m_) * kRhoBinsPer_m;
    e.cell[static_cast<std::size_t>(t)] =
        x >= 0 && x < rho_bins_ ? t * rho_bins_ + static_cast<int>(x) : kThetaBins * rho_bins_;
  }
}

void WallVote::cast(const Echo& e, int by) {
  for (const std::int32_t c : e.cell) count_[static_cast<std::size_t>(c)] += static_cast<std::int16_t>(by);
}

void WallVote::reanchor(const Pose2& at) {
  anchor_ = at;
  anchored_ = true;
  std::fill(count_.begin(), count_.end(), 0);
  for (auto& e : echoes_) {
    place(e);
    if (e.in) cast(e, +1);
  }
}

void WallVote::assign(const std::vector<Vec2>& points) {
  // Counts are 16 bits wide (the scans for the fullest cell then take eight at a time).
  if (points.size() > static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max()))
    throw std::length_error("WallVote: more than 32767 echoes to vote");
  echoes_.clear();
  for (const auto& p : points) echoes_.push_back({p, true, {}});
  robot_ = {};
  seen_ = 0;
  reanchor({});
}

void WallVote::update(const SensingMemory& trail, std::optional<double> axis_rad) {
  if (trail.capacity() > static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max()))
    throw std::length_error("WallVote: a memory of more than 32767 echoes");
  const auto& pts = trail.points();
  if (trail.added() < seen_) {  // another memory
    echoes_.clear();
    anchored_ = false;
  }
  const std::uint64_t fresh = trail.added() - std::min(seen_, trail.added());
  seen_ = trail.added();
  // The memory holds its newest pts.size() echoes: of ours, the last `kept`.
  const std::size_t kept = pts.size() > fresh ? pts.size() - static_cast<std::size_t>(fresh) : 0;
  while (echoes_.size() > kept) {
    if (echoes_.front().in) cast(echoes_.front(), -1);
    echoes_.pop_front();
  }
  const Pose2& pose = trail.pose();
  // (The vote's angles are 2 degrees apart: an axis off by a whole number of them is as good.)
  const double bin_rad = std::numbers::pi / kThetaBins;
  const bool moved = !anchored_ || (pose.position() - anchor_.position()).norm() > kReanchor_m ||
                     (axis_rad && std::abs(std::remainder(anchor_.theta_rad - *axis_rad, bin_rad)) > kAxisSlack_rad);
  for (std::size_t k = kept; k < pts.size(); ++k) {
    echoes_.push_back({pose.position() + rotate(pts[k], pose.theta_rad), false, {}});
    if (!moved) place(echoes_.back());
  }
  if (moved) reanchor({pose.x_m, pose.y_m, axis_rad ? wrap_angle(*axis_rad) : pose.theta_rad});
  const Vec2 at = rotate(pose.position() - anchor_.position(), -anchor_.theta_rad);
  robot_ = {at.x(), at.y(), wrap_angle(pose.theta_rad - anchor_.theta_rad)};
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const bool in = pts[k].norm() < def_.max_range_m;
    if (in != echoes_[k].in) cast(echoes_[k], in ? +1 : -1), echoes_[k].in = in;
  }
}

}  // namespace edi::behaviors
