#pragma once
// CROSS(door): through the door descriptor's opening, as the grid shows it close in.
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <optional>

namespace edi::behaviors {

/// CROSS(door): through the door descriptor's opening.
class Cross final : public FuzzyBehavior {
public:
  Cross(const std::string& rules_dir, const ControlSpace& space, std::string door, Vec2 hint = {0, 0});
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Cross>(a.rules_dir, a.space, a.id, a.target);
  }
  void update(const BehaviorInputs& in) override;
  /// Where the crossing leads: the plan's step sets it to the area beyond the door, and the
  /// way through is toward it. Pinned by "CROSS: goes through toward the area its step
  /// leads into, whichever side of the door's line it was first on".
  [[nodiscard]] std::optional<Vec2> toward() const override { return beyond_ ? *beyond_ : hint_; }
  void set_toward(const Vec2& p) override { beyond_ = p; }

private:
  std::string door_;
  Vec2 hint_;                   ///< the door's place on the map (toward(), until a step sets beyond_)
  std::optional<Vec2> beyond_;  ///< the area the crossing leads into, as the plan's step has it
  int side_ = 0;                ///< which side of the door the robot started on (+1 along the normal)
  /// Where the grid showed the opening, along the door's wall from the descriptor's centre:
  /// kept while the robot turns toward it, past where the jambs are looked for, and through
  /// the doorway.
  std::optional<double> opening_;
  int idle_cycles_ = 0;  ///< control cycles out of context in a row

public:
  /// How much the plan blends it in now. Out of context for a while (3 s), the next
  /// crossing picks its side afresh (a door crossed out and back); not at a blink: in the
  /// doorway, where in() wavers, a side picked afresh would be the one the robot has just
  /// come from, and it would turn round. Pinned by "CROSS: out of context for a blink in
  /// the doorway, it goes on the way it was going".
  void set_context(double c) override {
    idle_cycles_ = c < 0.02 ? idle_cycles_ + 1 : 0;
    if (idle_cycles_ >= kForgetCycles) {
      side_ = 0;
      opening_.reset();
    }
  }
  static constexpr int kForgetCycles = 30;
};

}  // namespace edi::behaviors
