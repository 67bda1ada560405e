#pragma once
// Choosing one control from a desirability function: the centroid of eq. (3), and a
// mode-safe choice for two-peaked desirability (the centroid of the highest mode), which
// never averages "swerve left" and "swerve right" into "straight on".

#include "edi/behaviors/control_space.hpp"

#include <optional>
#include <vector>

namespace edi::behaviors {

/// The chosen control, or nothing when no rule fired (the desirability is 0 everywhere).
/// Callers then use the variable's `fallback` (0: stop and do not turn).
[[nodiscard]] std::optional<double> defuzzify(const ControlVariable& var, const std::vector<double>& des,
                                              Defuzzifier how);

/// The same for variable `v` of a blended desirability, looking only at its support.
[[nodiscard]] std::optional<double> defuzzify(const ControlVariable& var, const Desirability& des, std::size_t v,
                                              Defuzzifier how);

/// The index range [first, last] of the mode that mode_safe would pick, for tests and plots.
struct ModeRange {
  int first = -1, last = -1;
};
[[nodiscard]] ModeRange highest_mode(const std::vector<double>& des, int first = 0, int last = -1);

}  // namespace edi::behaviors
