#include "edi/behaviors/rule_set.hpp"

#include <algorithm>
#include <sstream>

namespace edi::behaviors {

int RuleSet::input(const std::string& name) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i] == name) return static_cast<int>(i);
  return -1;
}

int RuleSet::predicate(const std::string& name) const {
  for (std::size_t i = 0; i < predicate_names_.size(); ++i)
    if (predicate_names_[i] == name) return static_cast<int>(i);
  return -1;
}

void RuleSet::update_predicates() {
  for (std::size_t i = 0; i < predicates_.size(); ++i) {
    const Predicate& p = predicates_[i];
    if (p.input >= 0) predicate_values_[i] = p.set(input_values_[static_cast<std::size_t>(p.input)]);
  }
}

double RuleSet::degree(std::size_t rule) const { return rules_[rule].antecedent.eval(predicate_values_.data(), logic_); }

void RuleSet::desirability(Desirability& out) const {
  for (const Rule& r : rules_) {
    if (r.variable < 0) continue;
    const double a = r.antecedent.eval(predicate_values_.data(), logic_);
    if (a <= kFireEpsilon) continue;
    const std::vector<double>& c = terms_[static_cast<std::size_t>(r.term)].samples;
    std::vector<double>& d = out.values[static_cast<std::size_t>(r.variable)];
    const std::size_t n = d.size();
    switch (logic_) {
      case Logic::min_max:
        for (std::size_t i = 0; i < n; ++i) d[i] = std::max(d[i], std::min(a, c[i]));
        break;
      case Logic::product:
        for (std::size_t i = 0; i < n; ++i) d[i] = fuzzy_or(logic_, d[i], a * c[i]);
        break;
      case Logic::lukasiewicz:
        for (std::size_t i = 0; i < n; ++i) d[i] = fuzzy_or(logic_, d[i], fuzzy_and(logic_, a, c[i]));
        break;
    }
  }
}

std::string RuleSet::to_text(const ControlSpace& space) const {
  std::ostringstream out;
  for (const Rule& r : rules_) {
    out << "IF " << r.antecedent.to_string(predicate_names_) << " THEN ";
    if (r.variable >= 0) out << space.var(r.variable).name << " " << terms_[static_cast<std::size_t>(r.term)].name;
    else out << r.behavior;
    out << "\n";
  }
  return out.str();
}

}  // namespace edi::behaviors
