#pragma once
// KEEP-OFF: reactive obstacle avoidance on the sensing memory (paper Fig. 6).
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// KEEP-OFF: reactive obstacle avoidance on the sensing memory.
class KeepOff final : public FuzzyBehavior {
public:
  KeepOff(const std::string& rules_dir, const ControlSpace& space);
  void update(const BehaviorInputs& in) override;
};

}  // namespace edi::behaviors
