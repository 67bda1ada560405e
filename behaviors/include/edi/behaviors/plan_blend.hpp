#pragma once
// The behaviors a plan names, built once each, and the blend of them by the plan's context
// rules (paper §3, eq. 4). A replan adds the behaviors it names anew and blends them all:
// those out of the new plan have no rule, so no context.

#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <memory>
#include <string>
#include <vector>

namespace edi::behaviors {

class PlanBlend {
public:
  explicit PlanBlend(const ControlSpace& space) : des_(space) {}
  [[nodiscard]] bool has(const std::string& name) const;
  void add(std::unique_ptr<FuzzyBehavior> behavior) { behaviors_.push_back(std::move(behavior)); }
  /// Blends every behavior built so far by `context`, the rules of the plan `text`.
  void install(RuleSet context, const ControlSpace& space, std::string text);

  [[nodiscard]] std::size_t size() const { return behaviors_.size(); }
  [[nodiscard]] FuzzyBehavior& behavior(std::size_t i) { return *behaviors_[i]; }
  [[nodiscard]] const FuzzyBehavior& behavior(std::size_t i) const { return *behaviors_[i]; }
  /// The i-th behavior's context degree this cycle (once blended).
  [[nodiscard]] double context(std::size_t i) const { return blend_->activations()[i].context; }
  /// The role of the behavior of this name (goal_directed when none is built).
  [[nodiscard]] BehaviorRole role_of(const std::string& name) const;
  [[nodiscard]] Blend& blend() { return *blend_; }
  [[nodiscard]] const Blend& blend() const { return *blend_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  /// This cycle's blended desirability (the behaviors updated, the predicates set).
  [[nodiscard]] const Desirability& desirability();

private:
  std::vector<std::unique_ptr<FuzzyBehavior>> behaviors_;
  std::unique_ptr<Blend> blend_;
  std::string text_;
  Desirability des_;
};

}  // namespace edi::behaviors
