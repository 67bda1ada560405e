#pragma once
// Context-dependent blending (eq. 4 and 5): context rules IF Cxt_j THEN B_j combine the
// desirability functions of behaviors, each discounted by the truth of its context:
//   Des(c) = max_j (Cxt_j AND Des_j(c)).
// A blend is itself a node, so blends nest to any depth; only the top is defuzzified.

#include "edi/behaviors/control_space.hpp"
#include "edi/behaviors/rule_set.hpp"

#include <string>
#include <vector>

namespace edi::behaviors {

/// Something that yields a desirability function per control variable: a behavior or a blend.
class BlendNode {
public:
  virtual ~BlendNode() = default;
  /// OR-s this node's desirability into `out`.
  virtual void desirability(Desirability& out) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

/// A behavior given by a rule set alone: its desirability is eq. (2) over its rules.
class RuleNode final : public BlendNode {
public:
  RuleNode(std::string name, RuleSet& rules) : name_(std::move(name)), rules_(rules) {}
  void desirability(Desirability& out) override { rules_.desirability(out); }
  [[nodiscard]] std::string name() const override { return name_; }

private:
  std::string name_;
  RuleSet& rules_;
};

class Blend final : public BlendNode {
public:
  /// `context` holds context rules (their consequents name behaviors); `children` are the
  /// nodes those names refer to. Throws RuleError if a rule names an unknown behavior.
  Blend(std::string name, RuleSet context, std::vector<BlendNode*> children, const ControlSpace& space);

  void desirability(Desirability& out) override;
  [[nodiscard]] std::string name() const override { return name_; }

  /// The context rules' predicates, set by the caller each cycle.
  [[nodiscard]] RuleSet& context() { return context_; }
  [[nodiscard]] const RuleSet& context() const { return context_; }

  /// What each child did this cycle: its context degree and its own desirability.
  struct Activation {
    std::string behavior;
    double context = 0.0;
    Desirability des;
  };
  [[nodiscard]] const std::vector<Activation>& activations() const { return activations_; }

private:
  std::string name_;
  RuleSet context_;
  std::vector<BlendNode*> children_;
  std::vector<std::vector<std::size_t>> rules_of_child_;
  std::vector<Activation> activations_;
};

}  // namespace edi::behaviors
