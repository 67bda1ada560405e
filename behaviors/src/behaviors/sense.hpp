#pragma once
// SENSE(corridor): perceptual; slows in the corridor while its walls are not anchored.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// SENSE(corridor): perceptual; slows in the corridor while its walls are not anchored.
class Sense final : public FuzzyBehavior {
public:
  Sense(const std::string& rules_dir, const ControlSpace& space, std::string corridor);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Sense>(a.rules_dir, a.space, a.id);
  }
  void update(const BehaviorInputs& in) override;

private:
  std::string corridor_;
};

}  // namespace edi::behaviors
