#include "behaviors/find.hpp"

#include "behaviors/common.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace edi::behaviors {

using detail::load;

Find::Find(const std::string& dir, const ControlSpace& space, std::string door)
    : FuzzyBehavior("FIND(" + door + ")", load(dir, "find.rules", space)), door_(std::move(door)) {}

void Find::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  const Vec2 p = in.pose.position();
  if (!d) {
    set("stretch_distance_m", 1e3), set("wall_distance_m", 1e3);
  } else {
    // Alongside: the distance along the wall beyond the stretch's ends.
    const Vec2 dir = d->span_b - d->span_a;
    const double len = dir.norm();
    const Vec2 u = len > 1e-9 ? Vec2(dir / len) : unit(d->wall_angle_rad);
    const double t = u.dot(p - d->span_a);
    set("stretch_distance_m", std::max({0.0, -t, t - len}));
    set("wall_distance_m", std::abs(Vec2(-u.y(), u.x()).dot(p - d->span_a)));
  }
  rules_mut().update_predicates();
}

}  // namespace edi::behaviors
