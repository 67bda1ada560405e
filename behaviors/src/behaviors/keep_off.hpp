#pragma once
// KEEP-OFF: reactive obstacle avoidance on the sensing memory (paper Fig. 6).
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// KEEP-OFF: reactive obstacle avoidance on the sensing memory.
class KeepOff final : public FuzzyBehavior {
public:
  KeepOff(const std::string& rules_dir, const ControlSpace& space);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<KeepOff>(a.rules_dir, a.space);
  }
  void update(const BehaviorInputs& in) override;
};

}  // namespace edi::behaviors
