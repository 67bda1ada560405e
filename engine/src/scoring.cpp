// Ground-truth scoring that the mind never sees: path length and clearance to people.
// Collisions are counted by the world's contact listener.
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>

namespace edi::engine {

void scoring_system(World& w) {
  Scoring& s = w.scoring();
  const Vec2 at = w.robot_position();
  s.path_length_m += (at - s.last_position).norm();
  s.last_position = at;
  const double r = w.level().robot.radius_m;
  for (std::size_t i = 0; i < w.walkers.size(); ++i) {
    const b2Body* b = w.bodies.get(w.walkers.owner(i)).body;
    const double d = (Vec2(b->GetPosition().x, b->GetPosition().y) - at).norm() - r - w.walkers.at(i).def.radius_m;
    if (d < s.min_clearance_people_m) {
      s.min_clearance_people_m = d;
      s.closest_person = w.walkers.at(i).def.id;
      s.closest_person_at_s = w.time_s();
    }
  }
}

}  // namespace edi::engine
