#pragma once
// The paper's self-localization (§5) as the fuzzy mind's localizer: the fuzzy location H
// (localization.hpp) predicted by odometry and fused with the walls and doors perceived,
// and dead reckoning corrected toward H only as far as H is reliable and narrow, never
// following a jump of H (jump_gate.hpp). From ignorance, H is used once it has been one
// narrow place for 3 s. Pinned by the tests of tests/behaviors/localization_test.cpp and
// "localizer: ..." (tests/behaviors/fuzzy_localizer_test.cpp).

#include "edi/behaviors/jump_gate.hpp"
#include "edi/behaviors/localization.hpp"
#include "edi/behaviors/localizer.hpp"

#include <memory>

namespace edi::behaviors {

class FuzzyLocalizer final : public Localizer {
public:
  /// H as the setup's localization asks (none: no H, and dead reckoning alone).
  explicit FuzzyLocalizer(const MindSetup& setup);
  void update(const OdometryIncrement& increment, const Percepts& percepts, DeadReckoning& pose) override;
  [[nodiscard]] bool has_estimate() const override { return localized_; }
  [[nodiscard]] std::optional<Descriptors::PoseKnown> known() const override { return known_; }
  [[nodiscard]] MindView::Location location() const override { return view_; }
  [[nodiscard]] std::optional<double> possibility(const Pose2& pose) const override;

private:
  ApproximateMap map_;                           ///< the map H is fitted to, as far as it may be off
  LocalizationDef def_;                          ///< how H was made, to make it again round dead reckoning
  std::unique_ptr<FuzzyLocation> location_;      ///< H; nullptr when the level turns localization off
  JumpGate jump_gate_;                           ///< whether H is followed, or has jumped
  bool localized_ = false;                       ///< H has been reliable at least once (from ignorance: not yet)
  bool settled_ = true;                          ///< H may be used (false from ignorance until it settles)
  int settled_cycles_ = 0;                       ///< from ignorance: cycles H has been one narrow place
  std::optional<Descriptors::PoseKnown> known_;  ///< how well H knows the pose, once settled
  MindView::Location view_;
};

}  // namespace edi::behaviors
