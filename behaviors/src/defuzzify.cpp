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
  // Split the universe into modes at local minima (and at zeros), then take the mode with
  // the highest peak; ties go to the larger area, then to the lower end of the universe.
  ModeRange best;
  double best_peak = 0, best_area = 0;
  int i = from;
  while (i < n) {
    while (i < n && des[static_cast<std::size_t>(i)] <= 0.0) ++i;
    if (i >= n) break;
    const int first = i;
    double peak = 0, area = 0;
    bool descending = false;
    for (; i < n; ++i) {
      const double y = des[static_cast<std::size_t>(i)];
      if (y <= 0.0) break;
      if (i > first) {
        const double prev = des[static_cast<std::size_t>(i - 1)];
        if (y < prev) descending = true;
        else if (y > prev && descending) break;  // a valley: the next mode starts here
      }
      peak = std::max(peak, y);
      area += y;
    }
    const int last = i - 1;
    if (peak > best_peak || (peak == best_peak && area > best_area)) {
      best = {first, last};
      best_peak = peak;
      best_area = area;
    }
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
