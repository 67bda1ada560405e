#include "behaviors/keep_off.hpp"

#include "behaviors/common.hpp"

namespace edi::behaviors {

using detail::load;

KeepOff::KeepOff(const std::string& dir, const ControlSpace& space)
    : FuzzyBehavior("KEEP-OFF", load(dir, "keep_off.rules", space)) {}

void KeepOff::update(const BehaviorInputs& in) {
  const Sectors s = in.sectors ? *in.sectors : sectors(*in.recent, in.radius_m);
  set("front_left_m", s.front_left_m);
  set("front_right_m", s.front_right_m);
  set("left_m", s.left_m);
  set("right_m", s.right_m);
  set("balance_m", (s.front_left_m + s.left_m) - (s.front_right_m + s.right_m));
  set("side_balance_m", s.left_m - s.right_m);
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
