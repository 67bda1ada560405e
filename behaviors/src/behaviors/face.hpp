#pragma once
// FACE(target): turn on the spot toward a place or door.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// FACE(target): turn on the spot toward a place or door.
class Face final : public FuzzyBehavior {
public:
  Face(const std::string& rules_dir, const ControlSpace& space, std::string target, Vec2 fallback);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Face>(a.rules_dir, a.space, a.id, a.target);
  }
  void update(const BehaviorInputs& in) override;

private:
  std::string target_;
  Vec2 fallback_;
};

}  // namespace edi::behaviors
