#include "edi/behaviors/plan_blend.hpp"

#include <algorithm>

namespace edi::behaviors {

bool PlanBlend::has(const std::string& name) const {
  return std::any_of(behaviors_.begin(), behaviors_.end(), [&](const auto& b) { return b->name() == name; });
}

void PlanBlend::install(RuleSet context, const ControlSpace& space, std::string text) {
  std::vector<BlendNode*> nodes;
  for (auto& b : behaviors_) nodes.push_back(b.get());
  blend_ = std::make_unique<Blend>("plan", std::move(context), nodes, space);
  text_ = std::move(text);
}

BehaviorRole PlanBlend::role_of(const std::string& name) const {
  for (const auto& b : behaviors_)
    if (b->name() == name) return b->role();
  return BehaviorRole::goal_directed;
}

const Desirability& PlanBlend::desirability() {
  des_.clear();
  blend_->desirability(des_);
  return des_;
}

}  // namespace edi::behaviors
