#include "behaviors/common.hpp"

namespace edi::behaviors::detail {

RuleSet load(const std::string& dir, const char* file, const ControlSpace& space) {
  return load_rules(dir + "/" + file, space);
}

double bearing_deg(const Pose2& pose, const Vec2& p) {
  const Vec2 d = p - pose.position();
  return rad_to_deg(wrap_angle(std::atan2(d.y(), d.x()) - pose.theta_rad));
}

std::vector<Span> free_gaps(std::vector<std::pair<double, double>> taken, double lo, double hi) {
  std::sort(taken.begin(), taken.end());
  std::vector<Span> out;
  double from = lo;
  for (const auto& [a, b] : taken) {
    if (std::min(a, hi) > from) out.push_back({from, std::min(a, hi)});
    from = std::max(from, b);
  }
  if (hi > from) out.push_back({from, hi});
  return out;
}

std::optional<Span> free_span(std::vector<std::pair<double, double>> blocked, double lo, double hi, double keep,
                              double near) {
  std::optional<Span> best;
  double best_cost = 1e9;
  for (const Span& g : free_gaps(std::move(blocked), lo, hi)) {
    if (g.hi - g.lo < 0.05) continue;
    const double cost = (keep >= g.lo && keep <= g.hi ? -1.0 : 0.0) + std::max({0.0, g.lo - near, near - g.hi}) -
                        0.5 * std::min(g.hi - g.lo, 1.0);
    if (cost < best_cost) {
      best_cost = cost;
      best = g;
    }
  }
  return best;
}

std::optional<Span> widest_gap(std::vector<std::pair<double, double>> taken, double lo, double hi) {
  std::optional<Span> best;
  for (const Span& g : free_gaps(std::move(taken), lo, hi))
    if (!best || g.hi - g.lo > best->hi - best->lo) best = g;
  return best;
}

}  // namespace edi::behaviors::detail
