#include "edi/behaviors/blending.hpp"

#include <algorithm>

namespace edi::behaviors {

Blend::Blend(std::string name, RuleSet context, std::vector<BlendNode*> children, const ControlSpace& space)
    : name_(std::move(name)), context_(std::move(context)), children_(std::move(children)) {
  rules_of_child_.resize(children_.size());
  for (std::size_t r = 0; r < context_.rules().size(); ++r) {
    const auto& rule = context_.rules()[r];
    if (rule.behavior.empty())
      throw RuleError(context_.file(), rule.line, 1,
                      "found a control rule in a context rule set; expected IF ... THEN BEHAVIOR");
    std::size_t k = 0;
    while (k < children_.size() && children_[k]->name() != rule.behavior) ++k;
    if (k == children_.size()) {
      std::string known;
      for (auto* c : children_) known += (known.empty() ? "" : ", ") + c->name();
      throw RuleError(context_.file(), rule.line, 1,
                      "found unknown behavior '" + rule.behavior + "'; expected one of " + known);
    }
    rules_of_child_[k].push_back(r);
  }
  for (auto* c : children_) activations_.push_back({c->name(), 0.0, Desirability(space)});
}

void Blend::desirability(Desirability& out) {
  const Logic logic = context_.logic();
  for (std::size_t k = 0; k < children_.size(); ++k) {
    Activation& act = activations_[k];
    // Several rules may blend in the same behavior: their contexts are OR-ed.
    double cxt = 0.0;
    for (std::size_t r : rules_of_child_[k]) cxt = fuzzy_or(logic, cxt, context_.degree(r));
    act.context = cxt;
    act.des.clear();
    if (cxt <= kFireEpsilon) continue;  // a behavior out of context costs nothing
    children_[k]->desirability(act.des);
    for (std::size_t v = 0; v < out.values.size(); ++v) {
      const int i0 = act.des.lo[v], i1 = act.des.hi[v] + 1;
      if (i1 <= i0) continue;
      out.touch(v, i0, i1 - 1);
      double* d = out.values[v].data();
      const double* b = act.des.values[v].data();
      if (logic == Logic::min_max) {
        for (int i = i0; i < i1; ++i) d[i] = std::max(d[i], std::min(cxt, b[i]));
      } else {
        for (int i = i0; i < i1; ++i) d[i] = fuzzy_or(logic, d[i], fuzzy_and(logic, cxt, b[i]));
      }
    }
  }
}

}  // namespace edi::behaviors
