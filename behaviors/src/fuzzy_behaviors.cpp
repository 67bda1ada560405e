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

Vec2 just_inside(const Rect& area, const Vec2& door, double depth_m) {
  // The edge nearest the door, by the door's signed distance inward from each (negative
  // outside); then abreast of the door on it, and depth_m in (no deeper than the middle).
  const double to_left = door.x() - area.x0, to_right = area.x1 - door.x();
  const double to_bottom = door.y() - area.y0, to_top = area.y1 - door.y();
  const double across_x = std::min(depth_m, area.width() / 2), across_y = std::min(depth_m, area.height() / 2);
  const double y = std::clamp(door.y(), area.y0, area.y1), x = std::clamp(door.x(), area.x0, area.x1);
  const double nearest = std::min({std::abs(to_left), std::abs(to_right), std::abs(to_bottom), std::abs(to_top)});
  if (nearest == std::abs(to_left)) return {area.x0 + across_x, y};
  if (nearest == std::abs(to_right)) return {area.x1 - across_x, y};
  if (nearest == std::abs(to_bottom)) return {x, area.y0 + across_y};
  return {x, area.y1 - across_y};
}

}  // namespace edi::behaviors
