#include "support/fuzzylite_bridge.hpp"

#include <sstream>
#include <stdexcept>

namespace edi::test {
namespace {

using behaviors::Formula;
using behaviors::FuzzySet;
using behaviors::RuleSet;

fl::Term* to_term(const std::string& name, const FuzzySet& s) {
  switch (s.shape()) {
    case FuzzySet::Shape::triangle: return new fl::Triangle(name, s.a(), s.b(), s.c());
    case FuzzySet::Shape::trapezoid: return new fl::Trapezoid(name, s.a(), s.b(), s.c(), s.d());
    case FuzzySet::Shape::ramp_up: return new fl::Ramp(name, s.a(), s.b());
    case FuzzySet::Shape::ramp_down: return new fl::Ramp(name, s.b(), s.a());
    case FuzzySet::Shape::singleton: break;
  }
  throw std::logic_error("singleton terms are not translated");
}

// Rebuilds a formula as fuzzylite antecedent text in negation normal form.
struct Node {
  enum Kind { atom, and_, or_ } kind;
  int predicate = -1;
  bool negated = false;
  std::vector<Node> kids;
};

Node to_tree(const Formula& f) {
  std::vector<Node> st;
  for (const auto& op : f.ops()) {
    using K = Formula::Op::Kind;
    switch (op.kind) {
      case K::predicate: st.push_back({Node::atom, op.predicate, false, {}}); break;
      case K::constant: throw std::logic_error("constants are not translated");
      case K::not_: {
        // Push the negation down (De Morgan) now, so only atoms carry it.
        std::vector<Node*> todo{&st.back()};
        while (!todo.empty()) {
          Node* n = todo.back();
          todo.pop_back();
          if (n->kind == Node::atom)
            n->negated = !n->negated;
          else {
            n->kind = n->kind == Node::and_ ? Node::or_ : Node::and_;
            for (auto& k : n->kids) todo.push_back(&k);
          }
        }
        break;
      }
      case K::and_:
      case K::or_: {
        Node b = st.back();
        st.pop_back();
        Node a = st.back();
        st.back() = {op.kind == K::and_ ? Node::and_ : Node::or_, -1, false, {a, b}};
        break;
      }
    }
  }
  return st.back();
}

std::string text(const Node& n, const RuleSet& rs) {
  if (n.kind == Node::atom) {
    const auto& p = rs.predicates()[static_cast<std::size_t>(n.predicate)];
    if (p.input < 0) throw std::logic_error("external predicate " + p.name + " has no fuzzylite input");
    return rs.inputs()[static_cast<std::size_t>(p.input)] + (n.negated ? " is not " : " is ") + p.name;
  }
  return "(" + text(n.kids[0], rs) + (n.kind == Node::and_ ? " and " : " or ") + text(n.kids[1], rs) + ")";
}

}  // namespace

FlEngine to_fuzzylite(const behaviors::ControlSpace& space, const RuleSet* context,
                      const std::vector<FlBehavior>& behaviors) {
  fl::fuzzylite::setMachEps(1e-12);
  FlEngine out;
  out.engine = std::make_unique<fl::Engine>("edi");
  auto add_inputs = [&](const RuleSet& rs) {
    for (const auto& p : rs.predicates()) {
      if (p.input < 0) continue;
      const std::string& in = rs.inputs()[static_cast<std::size_t>(p.input)];
      auto it = out.inputs.find(in);
      if (it == out.inputs.end()) {
        auto* v = new fl::InputVariable(in, -1e9, 1e9);
        out.engine->addInputVariable(v);
        it = out.inputs.emplace(in, v).first;
      }
      if (!it->second->hasTerm(p.name)) it->second->addTerm(to_term(p.name, p.set));
    }
  };
  if (context) add_inputs(*context);
  for (const auto& b : behaviors) add_inputs(*b.rules);

  for (int v = 0; v < space.size(); ++v) {
    const auto& var = space.var(v);
    auto* o = new fl::OutputVariable(var.name, var.min, var.max);
    o->setAggregation(new fl::Maximum);
    o->setDefuzzifier(new fl::Centroid(var.resolution));
    o->setDefaultValue(fl::nan);
    o->setLockPreviousValue(false);
    for (const auto& b : behaviors)
      for (const auto& t : b.rules->terms())
        if (t.variable == v && !o->hasTerm(t.name)) o->addTerm(to_term(t.name, t.set));
    out.engine->addOutputVariable(o);
    out.outputs.push_back(o);
  }

  auto* block = new fl::RuleBlock("rules");
  block->setConjunction(new fl::Minimum);
  block->setDisjunction(new fl::Maximum);
  block->setImplication(new fl::Minimum);
  block->setActivation(new fl::General);
  auto add_rule = [&](const std::string& antecedent, const RuleSet& rs, const RuleSet::Rule& r) {
    const std::string t = "if " + antecedent + " then " + space.var(r.variable).name + " is " +
                          rs.terms()[static_cast<std::size_t>(r.term)].name;
    block->addRule(fl::Rule::parse(t, out.engine.get()));
    if (!block->getRule(block->numberOfRules() - 1)->isLoaded())
      throw std::runtime_error("fuzzylite did not load: " + t);
  };
  if (!context) {
    const RuleSet& rs = *behaviors.at(0).rules;
    for (const auto& r : rs.rules()) add_rule(text(to_tree(r.antecedent), rs), rs, r);
  } else {
    for (const auto& cr : context->rules())
      for (const auto& b : behaviors) {
        if (b.name != cr.behavior) continue;
        const std::string cxt = text(to_tree(cr.antecedent), *context);
        for (const auto& r : b.rules->rules())
          add_rule(cxt + " and " + text(to_tree(r.antecedent), *b.rules), *b.rules, r);
      }
  }
  out.engine->addRuleBlock(block);
  std::string status;
  if (!out.engine->isReady(&status)) throw std::runtime_error("fuzzylite engine not ready: " + status);
  return out;
}

}  // namespace edi::test
