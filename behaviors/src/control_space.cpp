#include "edi/behaviors/control_space.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {

std::vector<double> ControlVariable::sampled(const FuzzySet& set) const {
  std::vector<double> out(static_cast<std::size_t>(resolution), 0.0);
  if (set.shape() == FuzzySet::Shape::singleton) {
    const int i = std::clamp(static_cast<int>(std::floor((set.a() - min) / dx())), 0, resolution - 1);
    out[static_cast<std::size_t>(i)] = 1.0;
    return out;
  }
  for (int i = 0; i < resolution; ++i) out[static_cast<std::size_t>(i)] = set(sample(i));
  return out;
}

ControlSpace::ControlSpace(ControlSpaceDef def) {
  vars_.push_back({"turn", "deg/s", -110.0, 110.0, def.turn_resolution, 0.0});
  vars_.push_back({"speed", "m/s", -0.2, 0.8, def.speed_resolution, 0.0});
}

int ControlSpace::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (vars_[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

Desirability::Desirability(const ControlSpace& space) {
  for (int i = 0; i < space.size(); ++i) {
    values.emplace_back(static_cast<std::size_t>(space.var(i).resolution), 0.0);
    lo.push_back(space.var(i).resolution);
    hi.push_back(-1);
  }
}

void Desirability::clear() {
  for (std::size_t v = 0; v < values.size(); ++v) {
    if (hi[v] >= lo[v]) std::fill(values[v].begin() + lo[v], values[v].begin() + hi[v] + 1, 0.0);
    lo[v] = static_cast<int>(values[v].size());
    hi[v] = -1;
  }
}

}  // namespace edi::behaviors
