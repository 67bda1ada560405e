#pragma once
// The robot's mind: a Perception in, a Command out, once per control cycle.
// It never sees ground truth. What it believes can be read (for rendering and metrics)
// through MindView, which is output only.

#include "edi/behaviors/perception.hpp"
#include "edi/behaviors/prior_map.hpp"

#include <memory>
#include <string>
#include <vector>

namespace edi::behaviors {

/// A named activation level, e.g. a behavior's context degree this cycle.
struct Activation {
  std::string name;
  double degree = 0.0;  ///< in [0, 1]
};

/// Read-only view of the mind's state after a cycle.
struct MindView {
  Pose2 estimate;                     ///< the mind's own point estimate of its pose (map frame)
  bool has_estimate = false;          ///< false while the mind has no idea where it is
  std::vector<Activation> activations;  ///< every behavior the mind has built, in order; a replan may add some
  std::vector<std::string> events;      ///< what the executive noticed, oldest first (never shrinks)
  /// The fuzzy location H, if the mind localizes itself: its point estimate and the
  /// half-extents of its core, for the ellipse and heading cone of Figs. 12-13.
  struct Location {
    bool present = false;
    Pose2 pose;
    double half_x_m = 0, half_y_m = 0, half_theta_rad = 0, reliability = 0;
    bool vacuous = false;
  } location;
};

class Mind {
public:
  virtual ~Mind() = default;
  /// One control cycle. Called at 10 Hz.
  virtual Command step(const Perception& perception) = 0;
  [[nodiscard]] virtual const MindView& view() const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

/// The controller Edi runs with: the fuzzy behavior-based mind (FuzzyMind). Throws
/// RuleError when a rule file or the plan is bad.
[[nodiscard]] std::unique_ptr<Mind> make_mind(const MindSetup& setup);

}  // namespace edi::behaviors
