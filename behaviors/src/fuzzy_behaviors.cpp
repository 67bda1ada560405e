// The fuzzy behaviors' common part: the sectors, the base class's debug view and inputs,
// and target_point. Each behavior is a file pair in behaviors/src/behaviors/; its rules are
// in behaviors/rules/.
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace edi::behaviors {

Sectors sectors(const SensingMemory& memory, double radius_m) {
  Sectors s;
  for (const Vec2& p : memory.points()) {
    const double a = rad_to_deg(std::atan2(p.y(), p.x()));
    const double d = std::max(0.0, p.norm() - radius_m);
    if (a >= 0 && a < 40)
      s.front_left_m = std::min(s.front_left_m, d);
    else if (a < 0 && a > -40)
      s.front_right_m = std::min(s.front_right_m, d);
    // The side arcs reach past abeam, to 100 deg: a long wall is always in view at 40-80
    // deg, a person being passed only until it is abreast, and with the arcs ending there
    // KEEP-OFF would ease the robot off the wall into the person. Pinned by "KEEP-OFF:
    // passing a person abreast, between it and a wall, does not ease off the wall into it".
    else if (a >= 40 && a < 100)
      s.left_m = std::min(s.left_m, d);
    else if (a <= -40 && a > -100)
      s.right_m = std::min(s.right_m, d);
  }
  return s;
}

std::vector<std::pair<std::string, double>> FuzzyBehavior::debug() const {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < rules_.inputs().size(); ++i)
    out.emplace_back(rules_.inputs()[i], rules_.input_values()[i]);
  for (std::size_t i = 0; i < rules_.predicate_names().size(); ++i)
    out.emplace_back(rules_.predicate_names()[i], rules_.predicate_values()[i]);
  return out;
}

void FuzzyBehavior::set(const char* input, double value) {
  const int i = rules_.input(input);
  if (i < 0)
    throw RuleError(rules_.file(), 1, 1,
                    std::string("the rules do not declare the input '") + input + "' that " + name_ + " sets");
  rules_.set_input(i, value);
}

Vec2 target_point(const Descriptors& d, const std::string& id, const Vec2& fallback) {
  if (const auto* p = d.place(id)) return p->rect.center();
  for (const auto& door : d.doors())
    if (door.id == id) return door.center;
  return fallback;
}

}  // namespace edi::behaviors
