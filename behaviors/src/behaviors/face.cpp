#include "behaviors/face.hpp"

#include "behaviors/common.hpp"

#include <utility>

namespace edi::behaviors {

using detail::bearing_deg;
using detail::load;

Face::Face(const std::string& dir, const ControlSpace& space, std::string target, Vec2 fallback)
    : FuzzyBehavior("FACE(" + target + ")", load(dir, "face.rules", space)),
      target_(std::move(target)),
      fallback_(fallback) {}

void Face::update(const BehaviorInputs& in) {
  set("target_bearing_deg", bearing_deg(in.pose, target_point(*in.descriptors, target_, fallback_)));
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
