#include "edi/behaviors/defuzzify.hpp"

namespace edi::behaviors {
namespace {

std::optional<double> centroid(const ControlVariable& var, const std::vector<double>& des, int first, int last) {
  // Written as fuzzylite writes it (midpoint samples, sum of x*y over sum of y) so the
  // oracle test can ask for agreement to 1e-9.
  double area = 0, moment = 0;
  const double dx = var.dx(), min = var.min;
  for (int i = first; i <= last; ++i) {
    const double y = des[static_cast<std::size_t>(i)];
    moment += y * (min + (i + 0.5) * dx);
    area += y;
  }
  if (!(area > 0.0)) return std::nullopt;
  return moment / area;
}

}  // namespace

ModeRange highest_mode(const std::vector<double>& des, int from, int to) {
  const int n = to < 0 ? static_cast<int>(des.size()) : to + 1;
  auto y = [&](int k) { return des[static_cast<std::size_t>(k)]; };
  // Modes are the stretches between significant valleys: a local minimum separates two
  // modes when it dips below half of the lower of the peaks on either side (zeros always
  // separate). Shallow dips, where neighbouring terms overlap, stay inside one mode. The
  // highest mode wins; ties go to the larger area, then to the lower end of the universe.
  ModeRange best;
  double best_peak = 0, best_area = 0;
  auto consider = [&](int first, int last) {
    double peak = 0, area = 0;
    for (int k = first; k <= last; ++k) {
      peak = std::max(peak, y(k));
      area += y(k);
    }
    if (peak > best_peak || (peak == best_peak && area > best_area)) {
      best = {first, last};
      best_peak = peak;
      best_area = area;
    }
  };
  int i = from;
  while (i < n) {
    while (i < n && y(i) <= 0.0) ++i;
    if (i >= n) break;
    const int start = i;
    while (i < n && y(i) > 0.0) ++i;
    const int end = i - 1;
    // Local minima inside [start, end]: where a descent turns into an ascent.
    std::vector<int> minima;
    bool descending = false;
    for (int k = start + 1; k <= end; ++k) {
      if (y(k) < y(k - 1))
        descending = true;
      else if (y(k) > y(k - 1) && descending) {
        minima.push_back(k - 1);
        descending = false;
      }
    }
    int first = start;
    for (std::size_t m = 0; m < minima.size(); ++m) {
      const int at = minima[m], next = m + 1 < minima.size() ? minima[m + 1] : end;
      double left = 0, right = 0;
      for (int k = first; k <= at; ++k) left = std::max(left, y(k));
      for (int k = at; k <= next; ++k) right = std::max(right, y(k));
      if (y(at) < 0.5 * std::min(left, right)) {
        consider(first, at);
        first = at + 1;
      }
    }
    consider(first, end);
  }
  return best;
}

std::optional<double> defuzzify(const ControlVariable& var, const Desirability& des, std::size_t v, Defuzzifier how) {
  const int lo = des.lo[v], hi = des.hi[v];
  if (hi < lo) return std::nullopt;
  const auto& values = des.values[v];
  if (how == Defuzzifier::centroid) return centroid(var, values, lo, hi);
  const ModeRange m = highest_mode(values, lo, hi);
  if (m.first < 0) return std::nullopt;
  return centroid(var, values, m.first, m.last);
}

std::optional<double> defuzzify(const ControlVariable& var, const std::vector<double>& des, Defuzzifier how) {
  if (how == Defuzzifier::centroid) return centroid(var, des, 0, static_cast<int>(des.size()) - 1);
  const ModeRange m = highest_mode(des);
  if (m.first < 0) return std::nullopt;
  return centroid(var, des, m.first, m.last);
}

}  // namespace edi::behaviors
