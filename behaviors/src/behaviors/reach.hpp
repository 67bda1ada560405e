#pragma once
// REACH(place): along the prior map's way, round what the grid holds, to the place.
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <optional>
#include <vector>

namespace edi::behaviors {

/// GO-TO/REACH(place): drive to the place's centre and stop on it.
class Reach final : public FuzzyBehavior {
public:
  Reach(const std::string& rules_dir, const ControlSpace& space, std::string place, Vec2 fallback);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Reach>(a.rules_dir, a.space, a.id, a.target);
  }
  void update(const BehaviorInputs& in) override;
  [[nodiscard]] double here() const;  ///< TargetHere: the degree of goal achievement
  [[nodiscard]] std::optional<double> achieved() const override { return here(); }
  /// How much the plan blends it in now: it plans its way only when it matters.
  void set_context(double c) override { context_ = c; }

private:
  std::string place_;
  Vec2 fallback_;
  double context_ = 0;
  std::vector<Vec2> way_;     ///< corners still to pass, the target last
  std::optional<Vec2> goal_;  ///< where the way to a place ends (the place, or beside it where it is not free)
  int turn_sign_ = 0;         ///< turning round to a target behind: +1 left, -1 right
  Vec2 planned_for_{1e9, 1e9};
  int since_plan_ = 0;
};

}  // namespace edi::behaviors
