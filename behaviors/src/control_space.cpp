#include "edi/behaviors/control_space.hpp"

#include "edi/behaviors/rule_set.hpp"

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

ControlSpace::ControlSpace(ControlSpaceDef def) : ControlSpace(from_file(default_rules_dir() + "/terms.rules", def)) {}

ControlSpace ControlSpace::from_file(const std::string& path, ControlSpaceDef def) {
  std::vector<ControlVariable> vars = load_outputs(path);
  if (def.turn_resolution > 0) vars[kTurn].resolution = def.turn_resolution;
  if (def.speed_resolution > 0) vars[kSpeed].resolution = def.speed_resolution;
  return ControlSpace(std::move(vars));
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
