#pragma once
// FIND(door): perceptual; a search pace alongside the stretch of wall where the door is.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// FIND(door): perceptual; a search pace alongside the stretch of wall where the door is.
class Find final : public FuzzyBehavior {
public:
  Find(const std::string& rules_dir, const ControlSpace& space, std::string door);
  void update(const BehaviorInputs& in) override;

private:
  std::string door_;
};

}  // namespace edi::behaviors
