#pragma once
// The robot's mind: a Perception in, a Command out, once per control cycle.
// It never sees ground truth. What it believes can be read (for rendering, traces and
// metrics) through MindView and MindInspection, which are output only.

#include "edi/core/mind_event.hpp"
#include "edi/core/mind_setup.hpp"
#include "edi/core/perception.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace edi {

/// A named activation level, e.g. a behavior's context degree this cycle.
struct Activation {
  std::string name;
  double degree = 0.0;  ///< in [0, 1]
  /// A perceptual behavior (it moves the robot so as to see, as SENSE and FIND do): pictures
  /// colour the way by the behavior steering, and such a one only when nothing else is.
  bool perceptual = false;
};

/// Read-only view of the mind's state after a cycle.
struct MindView {
  Pose2 estimate;                       ///< the mind's own point estimate of its pose (map frame)
  bool has_estimate = false;            ///< false while the mind has no idea where it is
  std::vector<Activation> activations;  ///< every behavior the mind has built, in order; a replan may add some
  std::vector<MindEvent> events;        ///< what the mind noticed, oldest first (never shrinks)
  /// The fuzzy location H, if the mind localizes itself: its point estimate and the
  /// half-extents of its core, for the ellipse and heading cone of Figs. 12-13.
  struct Location {
    bool present = false;
    Pose2 pose;
    double half_x_m = 0, half_y_m = 0, half_theta_rad = 0, reliability = 0;
    bool vacuous = false;
  } location;
};

/// A corridor as a mind has anchored it: its axis through `point`, its width, and the area
/// of the map it stands for; `degree` in [0, 1] is how well it is anchored.
struct SeenCorridor {
  Vec2 point{0, 0};
  double axis_rad = 0, width_m = 0;
  Rect area;
  double degree = 0;
};

/// A door as a mind has anchored it: its centre, the direction of its wall, its width.
struct SeenDoor {
  Vec2 center{0, 0};
  double wall_angle_rad = 0, width_m = 0;
  double degree = 0;
};

/// A mind's local occupancy grid: `cells` x `cells` values in [0, 1], row by row from
/// `origin` (its lowest corner), in the mind's frame. `values` lives as long as the mind's
/// next step.
struct GridView {
  int cells = 0;
  double cell_m = 0;
  Vec2 origin{0, 0};
  const float* values = nullptr;
};

/// What a mind shows of its workings beyond MindView, read-only and as plain data. The
/// engine and render read a mind through this and MindView alone, never by casting to a
/// concrete mind (compare Box2D's b2Draw and nav2_core's plugin interfaces). Every part is
/// optional: a mind without it returns nothing, and pictures and metrics then leave it out.
/// Pinned by "mind: the fuzzy mind shows its descriptors, grid, rules and H through
/// MindInspection" (tests/behaviors/fuzzy_mind_test.cpp).
class MindInspection {
public:
  virtual ~MindInspection() = default;
  /// The corridors and doors as anchored now, in the mind's frame.
  [[nodiscard]] virtual std::vector<SeenCorridor> seen_corridors() const { return {}; }
  [[nodiscard]] virtual std::vector<SeenDoor> seen_doors() const { return {}; }
  /// The walls perception extracted this cycle, robot frame.
  [[nodiscard]] virtual std::vector<Segment> seen_walls() const { return {}; }
  /// The local occupancy grid, in the mind's frame.
  [[nodiscard]] virtual std::optional<GridView> occupancy_grid() const { return std::nullopt; }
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

}  // namespace edi
