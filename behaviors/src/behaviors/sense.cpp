#include "behaviors/sense.hpp"

#include "behaviors/common.hpp"

#include <cmath>
#include <numbers>
#include <utility>

namespace edi::behaviors {

using detail::load;

Sense::Sense(const std::string& dir, const ControlSpace& space, std::string corridor)
    : FuzzyBehavior("SENSE(" + corridor + ")", load(dir, "sense.rules", space)), corridor_(std::move(corridor)) {}

void Sense::update(const BehaviorInputs& in) {
  const CorridorDescriptor* c = in.descriptors->corridor(corridor_);
  set("corridor_distance_m", c ? c->area.distance(in.pose.position()) : 1e3);
  const double skew = c ? std::abs(std::remainder(c->axis_rad - in.pose.theta_rad, std::numbers::pi)) : 0.0;
  set("lane_skew_deg", rad_to_deg(skew));
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
