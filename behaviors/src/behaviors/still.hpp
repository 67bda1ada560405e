#pragma once
// STILL: stop and hold.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// STILL: stop and hold.
class Still final : public FuzzyBehavior {
public:
  Still(const std::string& rules_dir, const ControlSpace& space);
  void update(const BehaviorInputs&) override { rules_mut().update_predicates(); }
};

}  // namespace edi::behaviors
