#pragma once
// What the behavior tests share: the control space, the rules directory, one behavior's
// recommendation defuzzified, a sensing memory from points, and a map with one door.
#include "edi/behaviors/defuzzify.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/core/mind_setup.hpp"
#include "support/test_world.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace edi::behaviors::test_support {

inline const ControlSpace kSpace;
inline const std::string kDir = edi::test::source_path("behaviors/rules");

struct Out {
  double turn_dps, speed_mps;
};
inline Out recommend(FuzzyBehavior& b, const BehaviorInputs& in) {
  b.update(in);
  Desirability d(kSpace);
  b.desirability(d);
  return {defuzzify(kSpace.var(0), d, 0, Defuzzifier::mode_safe).value_or(0.0),
          defuzzify(kSpace.var(1), d, 1, Defuzzifier::centroid).value_or(0.0)};
}
inline SensingMemory memory_with(const std::vector<Vec2>& pts) {
  SensingMemory m(50);
  Perception p;
  for (const Vec2& q : pts) {
    SonarReading r;
    r.angle_rad = std::atan2(q.y(), q.x());
    r.range_m = q.norm();
    r.max_range_m = 5;
    p.sonar.push_back(r);
  }
  m.update(p);
  return m;
}
// A map with one open door, D, at (5, 0) in a wall along y: through it is along +x.
inline PriorMap door_at_5() {
  PriorMap map;
  map.doors.push_back({"D", {5, 0}, 0.9, deg_to_rad(90), DoorState::open, true, {5, 0}, {5, 0}, {}});
  return map;
}

}  // namespace edi::behaviors::test_support
