#pragma once
// The robot's mind: a Perception in, a Command out, once per control cycle.
// It never sees ground truth. What it believes can be read (for rendering, traces and
// metrics) through MindView and MindInspection, which are output only.

#include "edi/behaviors/perception.hpp"
#include "edi/behaviors/prior_map.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace edi::behaviors {

class Descriptors;
struct Percepts;
class OccupancyGrid;

/// A named activation level, e.g. a behavior's context degree this cycle.
struct Activation {
  std::string name;
  double degree = 0.0;  ///< in [0, 1]
};

/// Read-only view of the mind's state after a cycle.
struct MindView {
  Pose2 estimate;                       ///< the mind's own point estimate of its pose (map frame)
  bool has_estimate = false;            ///< false while the mind has no idea where it is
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

/// What a mind shows of its workings beyond MindView, read-only. The engine and render
/// read a mind through this and MindView alone, never by casting to a concrete mind
/// (compare Box2D's b2Draw and nav2_core's plugin interfaces). Every part is optional: a
/// mind without it returns nothing, and pictures and metrics then leave it out.
/// Pinned by "mind: the fuzzy mind shows its descriptors, grid, rules and H through
/// MindInspection" (tests/behaviors/fuzzy_mind_test.cpp).
class MindInspection {
public:
  virtual ~MindInspection() = default;
  /// The descriptors (corridors, doors, places) as anchored now, in the mind's frame.
  [[nodiscard]] virtual const Descriptors* descriptors() const { return nullptr; }
  /// What perception extracted this cycle (walls, doors), robot frame.
  [[nodiscard]] virtual const Percepts* percepts() const { return nullptr; }
  /// The local occupancy grid, in the mind's frame.
  [[nodiscard]] virtual const OccupancyGrid* occupancy() const { return nullptr; }
  /// The context rule that blends `behavior` in, in the paper's notation
  /// ("IF ... THEN B"), or "" when no rule names it.
  [[nodiscard]] virtual std::string rule_for(const std::string& /*behavior*/) const { return {}; }
  /// The possibility, in [0, 1], of `pose` (map frame) under the mind's fuzzy location H;
  /// nothing when the mind keeps no H.
  [[nodiscard]] virtual std::optional<double> location_possibility(const Pose2& /*pose*/) const { return std::nullopt; }
};

/// A mind that cannot go on: its controller raised an error or answered what is not a
/// command (NaN, the wrong shape). It ends the episode; the CLI reports it in one line,
/// exit 2.
class MindError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Mind : public MindInspection {
public:
  ~Mind() override = default;
  /// One control cycle. Called at 10 Hz.
  virtual Command step(const Perception& perception) = 0;
  [[nodiscard]] virtual const MindView& view() const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

/// The controller Edi runs with: the fuzzy behavior-based mind (FuzzyMind). Throws
/// RuleError when a rule file or the plan is bad.
[[nodiscard]] std::unique_ptr<Mind> make_mind(const MindSetup& setup);

}  // namespace edi::behaviors
