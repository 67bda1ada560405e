#pragma once
// The mind's localizer: each cycle it is given the odometry increment and what perception
// extracted, and corrects the pose the mind acts on (dead reckoning) as far as it trusts
// itself. The fuzzy mind is built with one (FuzzyLocalizer, the paper's §5); a second (a
// particle filter) plugs in behind the same interface.

#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/features.hpp"
#include "edi/core/dead_reckoning.hpp"
#include "edi/core/mind.hpp"

#include <optional>

namespace edi::behaviors {

class Localizer {
public:
  virtual ~Localizer() = default;
  /// One cycle: predict by `increment`, fuse `percepts`, and correct `pose`.
  virtual void update(const OdometryIncrement& increment, const Percepts& percepts, DeadReckoning& pose) = 0;
  /// Whether the mind has any idea where it is (from ignorance: not until it settles).
  [[nodiscard]] virtual bool has_estimate() const = 0;
  /// How well the pose is known this cycle, for anchoring; nothing while it is not trusted.
  [[nodiscard]] virtual std::optional<Descriptors::PoseKnown> known() const = 0;
  /// The location as MindView shows it (present false for none).
  [[nodiscard]] virtual MindView::Location location() const = 0;
  /// The possibility of `pose` under the location; nothing when the localizer keeps none.
  [[nodiscard]] virtual std::optional<double> possibility(const Pose2& pose) const = 0;
};

}  // namespace edi::behaviors
