#pragma once
// The control variables every behavior of one controller shares: each is a discretized
// universe sampled at the midpoints x_i = min + (i + 1/2) dx, i < resolution (the same
// points as fuzzylite's centroid, so that the two agree exactly). They are declared in the
// rule files, beside the terms over them, as fuzzylite's FLL declares output variables:
//   output turn "deg/s" range -110 110 resolution 220 defuzzifier mode-safe default 0
// (behaviors/rules/terms.rules); nothing here fixes their ranges.

#include "edi/behaviors/fuzzy_set.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace edi::behaviors {

/// How one control is chosen from its desirability (defuzzify.hpp): the centroid of eq. (3),
/// or the centroid of the highest mode, which never averages "swerve left" and "swerve
/// right" into "straight on".
enum class Defuzzifier { centroid, mode_safe };

struct ControlVariable {
  std::string name;
  std::string units;
  double min = 0, max = 1;
  int resolution = 100;
  double fallback = 0;  ///< the value used when no rule fires (see defuzzify)
  Defuzzifier defuzzifier = Defuzzifier::centroid;

  [[nodiscard]] double dx() const { return (max - min) / resolution; }
  [[nodiscard]] double sample(int i) const { return min + (i + 0.5) * dx(); }
  /// Samples a fuzzy set on this universe. A singleton lands on its nearest sample.
  [[nodiscard]] std::vector<double> sampled(const FuzzySet& set) const;
};

/// Resolutions other than the rule file's (benchmarks and oracle tests sweep them); 0 keeps
/// the file's.
struct ControlSpaceDef {
  int turn_resolution = 0;
  int speed_resolution = 0;
};

/// Turn rate (deg/s, positive counter-clockwise) and speed (m/s). Index 0 is turn.
class ControlSpace {
public:
  /// The control space the default rules directory declares (its terms.rules).
  explicit ControlSpace(ControlSpaceDef def = {});
  explicit ControlSpace(std::vector<ControlVariable> vars) : vars_(std::move(vars)) {}
  /// The control space declared by the `output` statements of a rule file: turn first,
  /// then speed. Throws RuleError naming the file and line.
  [[nodiscard]] static ControlSpace from_file(const std::string& path, ControlSpaceDef def = {});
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
