#pragma once
// SENSE(corridor): perceptual; slows in the corridor while its walls are not anchored.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// SENSE(corridor): perceptual; slows in the corridor while its walls are not anchored.
class Sense final : public FuzzyBehavior {
public:
  Sense(const std::string& rules_dir, const ControlSpace& space, std::string corridor);
  void update(const BehaviorInputs& in) override;

private:
  std::string corridor_;
};

}  // namespace edi::behaviors
