#pragma once
// The control variables every behavior of one controller shares: each is a discretized
// universe sampled at the midpoints x_i = min + (i + 1/2) dx, i < resolution (the same
// points as fuzzylite's centroid, so that the two agree exactly).

#include "edi/behaviors/fuzzy_set.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace edi::behaviors {

struct ControlVariable {
  std::string name;
  std::string units;
  double min = 0, max = 1;
  int resolution = 100;
  double fallback = 0;  ///< the value used when no rule fires (see defuzzify)

  [[nodiscard]] double dx() const { return (max - min) / resolution; }
  [[nodiscard]] double sample(int i) const { return min + (i + 0.5) * dx(); }
  /// Samples a fuzzy set on this universe. A singleton lands on its nearest sample.
  [[nodiscard]] std::vector<double> sampled(const FuzzySet& set) const;
};

struct ControlSpaceDef {
  int turn_resolution = 220;    ///< turn rate -110..110 deg/s: 1 deg/s per sample
  int speed_resolution = 100;   ///< speed -0.2..0.8 m/s: 1 cm/s per sample
};

/// Turn rate (deg/s, positive counter-clockwise) and speed (m/s). Index 0 is turn.
class ControlSpace {
public:
  explicit ControlSpace(ControlSpaceDef def = {});
  ControlSpace(std::vector<ControlVariable> vars) : vars_(std::move(vars)) {}
  [[nodiscard]] int find(const std::string& name) const;
  [[nodiscard]] const ControlVariable& var(int i) const { return vars_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] ControlVariable& var(int i) { return vars_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] int size() const { return static_cast<int>(vars_.size()); }

  static constexpr int kTurn = 0;
  static constexpr int kSpeed = 1;

private:
  std::vector<ControlVariable> vars_;
};

/// One desirability function per control variable, sampled on its universe (eq. 2 and 4).
/// Each also keeps the index range outside which it is known to be 0, so that rules,
/// blends and defuzzifiers touch only the support of what fired.
struct Desirability {
  std::vector<std::vector<double>> values;
  std::vector<int> lo, hi;  ///< per variable: values are 0 outside [lo, hi]; empty when hi < lo

  explicit Desirability(const ControlSpace& space);
  Desirability() = default;
  void clear();
  /// Widens variable v's support to cover [first, last].
  void touch(std::size_t v, int first, int last) {
    lo[v] = std::min(lo[v], first);
    hi[v] = std::max(hi[v], last);
  }
};

}  // namespace edi::behaviors
