#pragma once
// Fuzzy connectives: a t-norm for AND, its t-conorm for OR, and 1 - x for NOT.
// Min/max is the paper's choice and the default.

#include <algorithm>
#include <string_view>

namespace edi::behaviors {

enum class Logic { min_max, product, lukasiewicz };

/// A rule (or a context) fires only when its degree exceeds this: a degree of 1e-16 is
/// rounding noise (1 - 0.9999999999999998), not a reason to act.
inline constexpr double kFireEpsilon = 1e-12;

[[nodiscard]] inline double fuzzy_and(Logic l, double a, double b) {
  switch (l) {
    case Logic::product: return a * b;
    case Logic::lukasiewicz: return std::max(0.0, a + b - 1.0);
    case Logic::min_max: break;
  }
  return std::min(a, b);
}

[[nodiscard]] inline double fuzzy_or(Logic l, double a, double b) {
  switch (l) {
    case Logic::product: return a + b - a * b;
    case Logic::lukasiewicz: return std::min(1.0, a + b);
    case Logic::min_max: break;
  }
  return std::max(a, b);
}

[[nodiscard]] inline double fuzzy_not(double a) { return 1.0 - a; }

/// "min-max", "product" or "lukasiewicz"; false if the name is none of them.
[[nodiscard]] inline bool parse_logic(std::string_view name, Logic& out) {
  if (name == "min-max" || name == "minmax")
    out = Logic::min_max;
  else if (name == "product")
    out = Logic::product;
  else if (name == "lukasiewicz")
    out = Logic::lukasiewicz;
  else
    return false;
  return true;
}

}  // namespace edi::behaviors
