#pragma once
// STILL: stop and hold.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// STILL: stop and hold.
class Still final : public FuzzyBehavior {
public:
  Still(const std::string& rules_dir, const ControlSpace& space);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Still>(a.rules_dir, a.space);
  }
  void update(const BehaviorInputs&) override { rules_mut().update_predicates(); }
};

}  // namespace edi::behaviors
