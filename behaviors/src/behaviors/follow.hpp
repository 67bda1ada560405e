#pragma once
// FOLLOW(corridor): the rules of Fig. 4 on the corridor descriptor, in a lane off what
// stands in the corridor.
#include "edi/behaviors/fuzzy_behaviors.hpp"

namespace edi::behaviors {

/// FOLLOW(corridor): the rules of Fig. 4 on the corridor descriptor, toward `toward`.
class Follow final : public FuzzyBehavior {
public:
  Follow(const std::string& rules_dir, const ControlSpace& space, std::string corridor, Vec2 toward);
  /// Its factory for the registry (behavior_registry.cpp).
  [[nodiscard]] static std::unique_ptr<FuzzyBehavior> build(const BehaviorArgs& a) {
    return std::make_unique<Follow>(a.rules_dir, a.space, a.id, a.task_goal());
  }
  void update(const BehaviorInputs& in) override;
  [[nodiscard]] std::optional<Vec2> toward() const override { return toward_; }
  void set_toward(const Vec2& p) override { toward_ = p; }

private:
  /// Where across the corridor to drive: 0 (the centerline) unless something ahead stands
  /// there; then the middle of the free part beside it.
  double free_lane(const BehaviorInputs& in, const CorridorDescriptor& c, const Vec2& dir, const Vec2& n);
  std::string corridor_;
  Vec2 toward_;
  double lane_ = 0;             ///< the lane chosen last cycle, kept while it stays free
  bool passing_close_ = false;  ///< last cycle's lane had something within kCloseAhead_m ahead
};

}  // namespace edi::behaviors
