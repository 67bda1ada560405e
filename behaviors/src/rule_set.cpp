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

double RuleSet::degree(std::size_t rule) const {
  return rules_[rule].antecedent.eval(predicate_values_.data(), logic_);
}

void RuleSet::desirability(Desirability& out) const {
  for (const Rule& r : rules_) {
    if (r.variable < 0) continue;
    const double a = r.antecedent.eval(predicate_values_.data(), logic_);
    if (a <= kFireEpsilon) continue;
    const Term& term = terms_[static_cast<std::size_t>(r.term)];
    if (term.last < term.first) continue;
    const auto v = static_cast<std::size_t>(r.variable);
    out.touch(v, term.first, term.last);
    double* d = out.values[v].data();
    const double* c = term.samples.data();
    // Only the term's support can change: elsewhere it is 0 and so is its conjunction.
    const int i0 = term.first, i1 = term.last + 1;
    switch (logic_) {
      case Logic::min_max:
        for (int i = i0; i < i1; ++i) d[i] = std::max(d[i], std::min(a, c[i]));
        break;
      case Logic::product:
        for (int i = i0; i < i1; ++i) d[i] = d[i] + a * c[i] - d[i] * a * c[i];
        break;
      case Logic::lukasiewicz:
        for (int i = i0; i < i1; ++i) d[i] = std::min(1.0, d[i] + std::max(0.0, a + c[i] - 1.0));
        break;
    }
  }
}

std::string RuleSet::to_text(const ControlSpace& space) const {
  std::ostringstream out;
  for (const Rule& r : rules_) {
    out << "IF " << r.antecedent.to_string(predicate_names_) << " THEN ";
    if (r.variable >= 0)
      out << space.var(r.variable).name << " " << terms_[static_cast<std::size_t>(r.term)].name;
    else
      out << r.behavior;
    out << "\n";
  }
  return out.str();
}

}  // namespace edi::behaviors
