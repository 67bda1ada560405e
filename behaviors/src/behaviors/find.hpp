#pragma once
// FIND(door): perceptual; a search pace alongside the stretch of wall where the door is.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// FIND(door): perceptual; a search pace alongside the stretch of wall where the door is.
class Find final : public FuzzyBehavior {
public:
  Find(const std::string& rules_dir, const ControlSpace& space, std::string door);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Find>(a.rules_dir, a.space, a.id);
  }
  void update(const BehaviorInputs& in) override;

private:
  std::string door_;
};

}  // namespace edi::behaviors
